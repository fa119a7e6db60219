#pragma once
// Progress of long work on stderr, silent for work that ends within two seconds. A background
// thread prints what update() last reported: on a terminal one line that rewrites itself 5 times
// a second, otherwise (a log file, a pipe) one line every 10 s. CORTICOMAP_PROGRESS=0 silences
// it. After printed progress, finish() (or the destructor) prints the total time.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace cm {

class Progress {
 public:
  Progress(std::string label, double total);
  void update(double done);  // cheap: stores the value (thread-safe)
  void finish();
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

 private:
  void run();
  std::string label_;
  double total_;
  bool terminal_ = false;
  bool printed_ = false;
  std::atomic<double> done_{0.0};
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread ticker_;
};

}  // namespace cm
