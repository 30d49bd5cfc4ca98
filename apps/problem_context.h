#pragma once
/// \file problem_context.h
/// What check2d and check3d share around deciding the problems of one input file: errors
/// raised while deciding a problem name the file and the line, like the parser's
/// ("grasps.jsonl: line 3: lp: r_max must be finite and positive"); with `--skip-bad` a bad
/// problem becomes a JSON error line in the output instead of stopping the file; nothing of the
/// output remains when the file is rejected (`Standard_output`).

#include "options.h"

#include <poinsot/geometry/error.h>
#include <poinsot/io/atomic_file.h>
#include <poinsot/io/grasp_json.h>
#include <poinsot/io/json_text.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <iostream>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace poinsot::apps {

/// rethrows the exception being handled with "SOURCE: line LINE: " in front of its message,
/// keeping its type (`Solver_failure` stays one). \pre called inside a catch block.
[[noreturn]] inline void rethrow_at(const std::string& source, std::size_t line) {
  const std::string prefix = source + ": line " + std::to_string(line) + ": ";
  try {
    throw;
  } catch (const Solver_failure& failure) {
    throw Solver_failure(prefix + failure.what());
  } catch (const Error& error) {
    throw Error(prefix + error.what());
  }
}

/// returns the name of an input in messages: "<stdin>" for "-".
inline std::string source_name(const std::string& file) { return file == "-" ? std::string("<stdin>") : file; }

/// adds check2d's and check3d's `--brief`, `--skip-bad` and `--threads` options to `command`.
inline void add_labelling_flags(CLI::App& command, bool& brief, bool& skip_bad, int& threads) {
  command.add_flag("--brief", brief,
                   "one short line per problem, for labelling many grasps: line, closure and quality only "
                   "(no name, no certificate; with --method all also agree)");
  command.add_flag("--skip-bad", skip_bad,
                   "JSON Lines: report a bad problem as {\"line\": N, \"error\": \"...\"} in its place and go on "
                   "(exit status 2 after all lines when any was bad)");
  add_integer_option(command, "--threads", threads, 0, max_threads,
                     "JSON Lines: 2 or more reads the input on a thread of its own while another decides and "
                     "writes; 1 does both on one; 0 (default): 2 when this process may run on 2 cores or more. "
                     "The output is the same for any count");
}

/// The bad problems of a file read with `--skip-bad`: each is reported in the output, in input
/// order, as {"line": N, "error": "the one-line message"}, and the file goes on.
class Skipped_problems {
 public:
  /// appends the error line of the problem at input line `line` to `output`.
  void add(std::string& output, std::size_t line, const std::string& message) {
    output += "{\"line\":";
    output += std::to_string(line);
    output += ",\"error\":";
    append_json_string(output, message);
    output += "}\n";
    ++m_count;
  }
  [[nodiscard]] std::size_t count() const { return m_count; }

  /// returns the exit status after the output is written: 0 when no problem was bad, else 2
  /// with one line on stderr saying how many were.
  int status(const std::string& source, std::size_t problems) const {
    if (m_count == 0) return 0;
    std::cerr << "poinsot: error: " << source << ": " << m_count << " of " << problems
              << " problems are bad (reported on stdout as \"error\" lines)\n";
    return 2;
  }

 private:
  std::size_t m_count = 0;
};

/// reserves `bytes` in `output` (nothing is touched yet) and asks the kernel for huge pages
/// there: an output of hundreds of megabytes otherwise takes a page fault every 4 KB, which
/// costs more than writing the lines on a virtual machine.
inline void reserve_output(std::string& output, std::size_t bytes) {
  output.reserve(bytes);
  constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(output.data()) + huge - 1) & ~(huge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(output.data()) + output.capacity()) & ~(huge - 1);
  if (end > begin)
    ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // a hint: failure is harmless
}

/// Standard output as check2d and check3d write their lines. When it is a regular file that
/// ends where writing starts (`> out.jsonl`, `>> out.jsonl`), or /dev/null, the lines are
/// written as they are made, a megabyte at a time (an output of hundreds of megabytes is not
/// held, and its pages need not be cleared by the kernel), and when the input turns out bad
/// the file is cut back to its length before (`ftruncate`; on SIGINT, SIGTERM and SIGHUP
/// too): nothing of the output remains, as if it had been held. Anything else (a pipe, a
/// terminal, a file with data after the write position) gets the whole output at the end.
class Standard_output {
 public:
  /// bytes gathered before they are written early
  static constexpr std::size_t chunk = std::size_t(1) << 20;

  Standard_output() {
    std::cout.flush();
    std::fflush(stdout);
    struct stat status {};
    if (::fstat(STDOUT_FILENO, &status) != 0) return;
    if (S_ISCHR(status.st_mode)) {
      struct stat null {};
      m_streaming = ::stat("/dev/null", &null) == 0 && S_ISCHR(null.st_mode) && null.st_rdev == status.st_rdev;
      return;
    }
    if (!S_ISREG(status.st_mode)) return;
    const int flags = ::fcntl(STDOUT_FILENO, F_GETFL);
    const off_t offset = ::lseek(STDOUT_FILENO, 0, SEEK_CUR);
    if (flags < 0 || offset < 0) return;
    if (!(flags & O_APPEND) && offset != status.st_size) return;  // writing would overwrite data for good
    m_start = (flags & O_APPEND) ? status.st_size : offset;
    m_truncate = m_streaming = true;
    truncate_standard_output_on_signal(static_cast<long long>(m_start));
  }
  /// a bad input (an exception on its way out) leaves standard output as it was.
  ~Standard_output() {
    if (!m_kept) cut_back();
  }
  Standard_output(const Standard_output&) = delete;
  Standard_output& operator=(const Standard_output&) = delete;

  /// returns whether lines are written as they are made.
  [[nodiscard]] bool streaming() const { return m_streaming; }
  /// writes and clears `output` when lines are written as they are made and it holds a chunk.
  void write_early(std::string& output) {
    if (!m_streaming || output.size() < chunk) return;
    std::fwrite(output.data(), 1, output.size(), stdout);
    output.clear();
  }
  /// writes the rest of the output; what was written stays, unless writing failed (a full
  /// disk: the file is cut back, and main reports the failure, which stdout's error flag keeps).
  void finish(const std::string& output) {
    std::fwrite(output.data(), 1, output.size(), stdout);
    std::fflush(stdout);
    m_kept = true;
    if (std::ferror(stdout)) cut_back();
    else if (m_truncate) keep_standard_output_on_signal();
  }

 private:
  void cut_back() {
    if (!m_truncate) return;
    std::fflush(stdout);
    if (::ftruncate(STDOUT_FILENO, m_start) == 0) ::lseek(STDOUT_FILENO, m_start, SEEK_SET);
    keep_standard_output_on_signal();
    m_truncate = false;
  }

  bool m_streaming = false, m_truncate = false, m_kept = false;
  off_t m_start = 0;
};

/// What reading and deciding every problem of one input left (`check_problems`).
struct Checked_problems {
  std::string output;                ///< the JSON lines (and, with --skip-bad, the error lines)
  Skipped_problems skipped;
  std::size_t problems = 0;          ///< problems read, bad ones included
  std::string dimension_error;       ///< without --skip-bad: the first problem of the other dimension
  std::exception_ptr decide_error;   ///< without --skip-bad: the first problem that could not be decided
};

/// returns the threads `check_problems` may use for `--threads threads` (0: the cores this
/// process may run on, `sched_getaffinity`).
inline int reading_threads(int threads) {
  if (threads > 0) return threads;
  cpu_set_t cpus;
  CPU_ZERO(&cpus);
  if (::sched_getaffinity(0, sizeof cpus, &cpus) != 0) return 1;
  return std::max(1, CPU_COUNT(&cpus));
}

/// What the reader gives the decider, in input order: a problem, a bad problem (with
/// `--skip-bad`: its line and message), or what stops the input (the exception `next` threw).
struct Read_item {
  enum class Kind { problem, bad, stop };
  Kind kind = Kind::problem;
  Grasp_problem problem;  ///< kind problem (its storage is reused by the next read)
  std::size_t line = 0;   ///< kind bad
  std::string message;    ///< kind bad
  std::exception_ptr stop;
};

/// reads the next item of `reader` into `item`; returns false at the end of the input. Throws
/// nothing: an input bad as a whole (`Grasp_input_error`), a bad problem without `skip_bad`
/// and anything unexpected become a `stop` item, after which nothing more may be read.
inline bool read_item(Grasp_problem_reader& reader, bool skip_bad, Read_item& item) {
  try {
    if (!reader.next(item.problem)) return false;
    item.kind = Read_item::Kind::problem;
  } catch (const Grasp_input_error&) {
    item.kind = Read_item::Kind::stop;  // the input as a whole (a NUL byte): never skipped
    item.stop = std::current_exception();
  } catch (const Error& error) {
    if (skip_bad) {
      item.kind = Read_item::Kind::bad;
      item.line = reader.line();
      item.message = error.what();
    } else {
      item.kind = Read_item::Kind::stop;
      item.stop = std::current_exception();
    }
  } catch (...) {
    item.kind = Read_item::Kind::stop;
    item.stop = std::current_exception();
  }
  return true;
}

/// Reads the items of one input on a thread of its own, a batch at a time, while the caller
/// decides the batches before (`next_batch`): the batches come in input order and hold the
/// items `read_item` gives, so what the caller does with them is what it does reading one at
/// a time. A few batches are in flight; their storage is reused.
class Read_ahead {
 public:
  static constexpr std::size_t batch_size = 1024;  ///< items per batch
  static constexpr std::size_t batches = 8;        ///< batches in flight

  Read_ahead(Grasp_problem_reader& reader, bool skip_bad) {
    for (Batch& batch : m_batches) batch.items.resize(batch_size);
    m_thread = std::thread([this, &reader, skip_bad] { read_all(reader, skip_bad); });
  }
  /// stops the reading thread (an exception while deciding leaves the rest unread).
  ~Read_ahead() {
    {
      std::lock_guard lock(m_mutex);
      m_abandoned = true;
    }
    m_changed.notify_all();
    m_thread.join();
  }
  Read_ahead(const Read_ahead&) = delete;
  Read_ahead& operator=(const Read_ahead&) = delete;

  /// returns the items of the next batch (empty at the end of the input); the items of the
  /// batch returned before may be overwritten from now on.
  std::span<Read_item> next_batch() {
    std::unique_lock lock(m_mutex);
    if (m_taken > 0) ++m_done;  // the batch returned before is decided
    m_changed.notify_all();
    m_changed.wait(lock, [&] { return m_read > m_taken || m_ended; });
    if (m_read == m_taken) return {};  // the end of the input
    Batch& batch = m_batches[m_taken++ % batches];
    return {batch.items.data(), batch.count};
  }

 private:
  struct Batch {
    std::vector<Read_item> items;
    std::size_t count = 0;
  };

  void read_all(Grasp_problem_reader& reader, bool skip_bad) {
    for (std::size_t index = 0;; ++index) {
      {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return m_abandoned || index - m_done < batches; });
        if (m_abandoned) return;
      }
      Batch& batch = m_batches[index % batches];
      batch.count = 0;
      bool end = false;
      while (batch.count < batch_size) {
        Read_item& item = batch.items[batch.count];
        if (!read_item(reader, skip_bad, item)) {
          end = true;
          break;
        }
        ++batch.count;
        if (item.kind == Read_item::Kind::stop) {
          end = true;
          break;
        }
      }
      {
        std::lock_guard lock(m_mutex);
        if (batch.count > 0) ++m_read;
        m_ended = end;
      }
      m_changed.notify_all();
      if (end) return;
    }
  }

  std::array<Batch, batches> m_batches;
  std::mutex m_mutex;
  std::condition_variable m_changed;
  std::size_t m_read = 0, m_taken = 0, m_done = 0;  ///< batches read, returned, decided
  bool m_ended = false, m_abandoned = false;
  std::thread m_thread;
};

/// reads, decides and writes into one buffer, problem by problem (check2d, check3d): the
/// caller prints it at the end (`out.finish`), or `out` writes it as it grows. `decide(problem, output)` appends a problem's line;
/// `decided(problem)` runs after each problem decided (check2d draws it). Without `skip_bad`
/// the first bad problem rejects the file, and the error reported is as if the whole file were
/// read first: a reading error is thrown at once (a malformed or invalid problem anywhere);
/// the first problem of the other dimension and the first that could not be decided are kept
/// (the caller throws them in that order) while only the reading goes on. With `skip_bad` bad
/// problems become error lines; an input bad as a whole and a solver failure still stop it.
/// With `threads` 2 or more (`reading_threads`), one thread reads ahead while this one decides
/// and writes (`Read_ahead`); `decide` and `decided` run on this thread only, in input order,
/// and the output, the errors and the exit status are the same as with one thread.
template <class Decide, class Decided>
Checked_problems check_problems(Grasp_problem_reader& reader, const std::string& source, int dimension, bool skip_bad,
                                std::size_t reserve, Standard_output& out, int threads, Decide&& decide,
                                Decided&& decided) {
  Checked_problems checked;
  reserve_output(checked.output, out.streaming() ? 2 * Standard_output::chunk : reserve);
  // takes one item in input order (the loop of one thread, as if the whole file were read)
  auto take = [&](Read_item& item) {
    if (item.kind == Read_item::Kind::stop) std::rethrow_exception(item.stop);
    ++checked.problems;
    if (item.kind == Read_item::Kind::bad) {
      checked.skipped.add(checked.output, item.line, item.message);
      return;
    }
    const Grasp_problem& problem = item.problem;
    if (problem.dimension() != dimension) {
      const std::string other = std::to_string(5 - dimension);
      const std::string message = source + ": line " + std::to_string(problem.line) + ": a dimension " + other +
                                  " problem (use poinsot check" + other + "d)";
      if (skip_bad) checked.skipped.add(checked.output, problem.line, message);
      else if (checked.dimension_error.empty()) checked.dimension_error = message;
      return;
    }
    if (!checked.dimension_error.empty() || checked.decide_error) return;  // only the reading goes on
    const std::size_t size = checked.output.size();
    try {
      try {
        decide(problem, checked.output);
      } catch (const Error&) {
        rethrow_at(source, problem.line);
      }
    } catch (const Solver_failure&) {
      checked.output.resize(size);
      if (skip_bad) throw;  // not bad input: it still stops the file (exit 1)
      checked.decide_error = std::current_exception();
      return;
    } catch (const Error& error) {
      checked.output.resize(size);
      if (skip_bad) checked.skipped.add(checked.output, problem.line, error.what());
      else checked.decide_error = std::current_exception();
      return;
    }
    decided(problem);
    out.write_early(checked.output);
  };
  std::optional<Read_ahead> read_ahead;
  if (reading_threads(threads) >= 2) {
    try {
      read_ahead.emplace(reader, skip_bad);
    } catch (const std::system_error&) {  // no thread to be had: this one reads too
    }
  }
  if (read_ahead) {
    for (std::span<Read_item> batch = read_ahead->next_batch(); !batch.empty(); batch = read_ahead->next_batch())
      for (Read_item& item : batch) take(item);
  } else {
    Read_item item;
    while (read_item(reader, skip_bad, item)) take(item);
  }
  return checked;
}

}  // namespace poinsot::apps
