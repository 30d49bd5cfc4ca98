#pragma once
/// \file progress.h
/// A one-line progress display on stderr, shown only when stderr is a terminal.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace poinsot::apps {

class Progress {
 public:
  Progress(std::string label, long long total)
      : m_label(std::move(label)), m_total(total), m_enabled(isatty(STDERR_FILENO) != 0) {}
  ~Progress() { finish(); }

  /// reports that `done` of `total` units are finished (redraws at most every 100 ms).
  void update(long long done) {
    if (!m_enabled) return;
    const auto now = std::chrono::steady_clock::now();
    if (done < m_total && now - m_last_draw < std::chrono::milliseconds(100)) return;
    m_last_draw = now;
    const double fraction = m_total > 0 ? static_cast<double>(done) / m_total : 1.0;
    std::fprintf(stderr, "\r%s: %lld/%lld (%3.0f%%)", m_label.c_str(), done, m_total, 100.0 * fraction);
    std::fflush(stderr);
    m_drawn = true;
  }

  /// changes the total (when it is known only once the work starts).
  void set_total(long long total) { m_total = total; }

  void finish() {
    if (m_enabled && m_drawn) std::fprintf(stderr, "\n");
    m_drawn = false;
  }

 private:
  std::string m_label;
  long long m_total;
  bool m_enabled;
  bool m_drawn = false;
  std::chrono::steady_clock::time_point m_last_draw{};
};

}  // namespace poinsot::apps
