#include <poinsot/geometry/error.h>
#include <poinsot/io/atomic_file.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <unistd.h>
#include <vector>

namespace poinsot {
namespace {

namespace fs = std::filesystem;

/// Temporary files to remove if a termination signal arrives: fixed storage, so that the
/// handler only reads memory and calls unlink (async-signal-safe).
constexpr int max_pending = 64;
constexpr std::size_t max_path = 4096;
char pending_paths[max_pending][max_path];
volatile std::sig_atomic_t pending_used[max_pending];
std::mutex pending_mutex;

/// The length standard output (a regular file) is cut back to on a signal; -1: none.
std::atomic<long long> standard_output_length{-1};
static_assert(std::atomic<long long>::is_always_lock_free);  // read in the signal handler

extern "C" void remove_pending_and_reraise(int signal_number) {
  for (int i = 0; i < max_pending; ++i)
    if (pending_used[i]) ::unlink(pending_paths[i]);
  if (const long long length = standard_output_length.load(); length >= 0) {
    [[maybe_unused]] const int ignored = ::ftruncate(1, static_cast<off_t>(length));
  }
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction current{};
      sigaction(signal_number, nullptr, &current);
      if (current.sa_handler != SIG_DFL) continue;  // the process chose its own handling
      struct sigaction action{};
      action.sa_handler = remove_pending_and_reraise;
      sigemptyset(&action.sa_mask);
      sigaction(signal_number, &action, nullptr);
    }
  });
}

/// A temporary file registered for removal on a signal while it exists.
class Pending_file {
 public:
  explicit Pending_file(fs::path path) : m_path(std::move(path)) {
    install_handlers();
    const std::string text = m_path.string();
    if (text.size() >= max_path) return;
    std::lock_guard lock(pending_mutex);
    for (int i = 0; i < max_pending; ++i)
      if (!pending_used[i]) {
        std::memcpy(pending_paths[i], text.c_str(), text.size() + 1);
        pending_used[i] = 1;
        m_slot = i;
        return;
      }
  }
  ~Pending_file() {
    if (!m_kept) std::remove(m_path.c_str());
    release();
  }
  Pending_file(const Pending_file&) = delete;
  Pending_file& operator=(const Pending_file&) = delete;

  const fs::path& path() const { return m_path; }
  /// the file was renamed away: nothing to remove
  void keep() {
    m_kept = true;
    release();
  }

 private:
  void release() {
    if (m_slot < 0) return;
    std::lock_guard lock(pending_mutex);
    pending_used[m_slot] = 0;
    m_slot = -1;
  }
  fs::path m_path;
  int m_slot = -1;
  bool m_kept = false;
};

/// returns the file that writing `path` replaces: `path` itself, or the final target of a
/// symbolic link (relative link targets resolved against the link's directory)
fs::path resolved_target(const std::string& path) {
  fs::path target(path);
  for (int depth = 0; depth < 40; ++depth) {
    std::error_code error;
    if (!fs::is_symlink(fs::symlink_status(target, error))) return target;
    const fs::path link = fs::read_symlink(target, error);
    if (error) return target;
    target = link.is_absolute() ? link : target.parent_path() / link;
  }
  throw Error(path + ": too many levels of symbolic links");
}

fs::path temporary_for(const fs::path& target, std::size_t index) {
  fs::path temporary = target;
  temporary.replace_filename("." + target.filename().string() + ".tmp" + std::to_string(getpid()) + "-" +
                             std::to_string(index));
  return temporary;
}

void write_temporary(const std::string& path, const fs::path& temporary, std::string_view content) {
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(path + ": cannot open for writing");
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.flush();
  if (!out) throw Error(path + ": write failed");
}

}  // namespace

void truncate_standard_output_on_signal(long long length) {
  install_handlers();
  standard_output_length.store(length);
}

void keep_standard_output_on_signal() { standard_output_length.store(-1); }

void check_output_path(const std::string& path) {
  if (path.empty()) throw Error("an output path is empty");
  const fs::path target = resolved_target(path);
  std::error_code error;
  const fs::file_status status = fs::status(target, error);
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw Error(path + ": exists and is not a regular file (" +
                (fs::is_directory(status) ? std::string("a directory") : std::string("a device, FIFO or socket")) + ")");
  const fs::path directory = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(directory, error)) throw Error(path + ": directory " + directory.string() + " does not exist");
  if (::access(directory.c_str(), W_OK) != 0) throw Error(path + ": directory " + directory.string() + " is not writable");
}

void write_file_atomically(const std::string& path, std::string_view content) {
  const std::pair<std::string, std::string> file{path, std::string(content)};
  write_files_atomically(std::span(&file, 1));
}

void write_files_atomically(std::span<const std::pair<std::string, std::string>> files) {
  std::vector<fs::path> targets;
  for (const auto& [path, content] : files) {
    check_output_path(path);
    targets.push_back(resolved_target(path));
  }
  std::vector<std::unique_ptr<Pending_file>> temporaries;
  for (std::size_t i = 0; i < files.size(); ++i) {
    temporaries.push_back(std::make_unique<Pending_file>(temporary_for(targets[i], i)));
    write_temporary(files[i].first, temporaries.back()->path(), files[i].second);
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code error;
    fs::rename(temporaries[i]->path(), targets[i], error);
    if (error) throw Error(files[i].first + ": cannot write (" + error.message() + ")");
    temporaries[i]->keep();
  }
}

}  // namespace poinsot
