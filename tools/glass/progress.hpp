// The glass command's progress bar: on stderr, only when stderr is a terminal, only once a
// render has taken longer than a second (a quick render prints nothing), erased at the end.
//
// render() reports the fraction done between draws (RenderOptions::progress); a ticker thread
// redraws the bar ten times a second, so the elapsed time keeps moving through one long draw.
// The bar only reads an atomic and writes stderr: it cannot change the image.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

namespace glass_cli {

class ProgressBar {
 public:
  explicit ProgressBar(bool wanted) : enabled_(wanted && isatty(STDERR_FILENO) == 1) {
    if (enabled_) ticker_ = std::thread([this] { tick(); });
  }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  ~ProgressBar() { finish(); }

  // RenderOptions::progress; safe from any thread.
  void update(double fraction) { fraction_.store(std::clamp(fraction, 0.0, 1.0), std::memory_order_relaxed); }

  // Stops the ticker and erases the bar, if one was drawn, before anything else is printed.
  void finish() {
    if (!ticker_.joinable()) return;
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    wake_.notify_one();
    ticker_.join();
    if (drawn_) {
      std::fputs("\r\033[K", stderr);  // carriage return, erase to the end of the line (ECMA-48 EL)
      std::fflush(stderr);
    }
  }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr int kWidth = 30;

  void tick() {
    std::unique_lock lock(mutex_);
    while (!wake_.wait_for(lock, std::chrono::milliseconds(100), [this] { return done_; })) {
      const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
      if (seconds < 1.0) continue;
      const double f = fraction_.load(std::memory_order_relaxed);
      const int filled = int(f * kWidth);
      std::string line = "\r  rendering [";
      line.append(std::size_t(filled), '#');
      line.append(std::size_t(kWidth - filled), '.');
      char tail[48];
      std::snprintf(tail, sizeof tail, "] %3d%%  %.1f s", int(f * 100), seconds);
      line += tail;
      std::fputs(line.c_str(), stderr);
      std::fflush(stderr);
      drawn_ = true;
    }
  }

  const bool enabled_;
  const Clock::time_point start_ = Clock::now();
  std::atomic<double> fraction_{0.0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  bool drawn_ = false;  // written by the ticker only, read after it is joined
  std::thread ticker_;
};

}  // namespace glass_cli
