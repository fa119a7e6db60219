#include "core/progress.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace cm {

namespace {
constexpr auto kQuiet = std::chrono::seconds(2);  // no output for work shorter than this
constexpr auto kTerminalEvery = std::chrono::milliseconds(200);
constexpr auto kLogEvery = std::chrono::milliseconds(10000);
}  // namespace

Progress::Progress(std::string label, double total) : label_(std::move(label)), total_(total) {
  const char* env = std::getenv("CORTICOMAP_PROGRESS");
  terminal_ = ::isatty(2);
  start_ = std::chrono::steady_clock::now();
  if (!(env && std::string(env) == "0")) ticker_ = std::thread([this] { run(); });
}

void Progress::update(double done) { done_.store(done, std::memory_order_relaxed); }

void Progress::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (wake_.wait_until(lock, start_ + kQuiet, [this] { return stop_; })) return;
  for (;;) {
    const double pct = total_ > 0 ? 100.0 * done_.load(std::memory_order_relaxed) / total_ : 0.0;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (terminal_)
      std::fprintf(stderr, "\r%s: %5.1f %% (%.0f s)", label_.c_str(), pct, s);
    else
      std::fprintf(stderr, "%s: %.1f %% after %.0f s\n", label_.c_str(), pct, s);
    std::fflush(stderr);
    printed_ = true;
    if (wake_.wait_for(lock, terminal_ ? kTerminalEvery : kLogEvery, [this] { return stop_; })) return;
  }
}

void Progress::finish() {
  if (!ticker_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  ticker_.join();
  if (!printed_) return;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, terminal_ ? "\r%s: done in %.2f s\n" : "%s: done in %.2f s\n", label_.c_str(), s);
}

Progress::~Progress() { finish(); }

}  // namespace cm
