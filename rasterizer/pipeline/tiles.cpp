// The thread pool behind parallel_for: threads made once, on first use, and kept for the
// process's life, so a draw pays for waking them, not for creating them.
#include "tiles.hpp"

#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>

#include "counters.hpp"

namespace glass {

int resolve_threads(int requested) {
  if (requested < 0 || requested > kMaxThreads)
    throw Error("draw: threads must be 0 (all cores) to " + std::to_string(kMaxThreads) + "; got " +
                std::to_string(requested));
  if (requested > 0) return requested;
  static const int from_environment = [] {
    const char* text = std::getenv("GLASS_THREADS");
    if (!text || !*text) return 0;
    char* end = nullptr;
    const long n = std::strtol(text, &end, 10);
    if (*end != '\0' || n < 1 || n > kMaxThreads)
      throw Error(std::string("GLASS_THREADS=") + text + ": expected a whole number of threads from 1 to " +
                  std::to_string(kMaxThreads));
    return int(n);
  }();
  if (from_environment > 0) return from_environment;
  static const int cores = std::max(1, int(std::thread::hardware_concurrency()));
  return cores;
}

namespace {

struct Job {
  std::size_t count = 0;
  const IndexBody* body = nullptr;
  int helpers_wanted = 0;
  int helpers_joined = 0;  // guarded by Pool::mutex, as are the members below
  int helpers_running = 0;
  SimulationCounters helper_counters{};
  std::exception_ptr error{};
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
};

class Pool {
 public:
  static Pool& instance() {
    static Pool pool;
    return pool;
  }

  void run(std::size_t count, int threads, const IndexBody& body) {
    Job job;
    job.count = count;
    job.body = &body;
    job.helpers_wanted = int(std::min<std::size_t>(std::size_t(threads), count)) - 1;
    {
      std::lock_guard lock(mutex_);
      while (int(workers_.size()) < job.helpers_wanted) workers_.emplace_back([this] { work(); });
      jobs_.push_back(&job);  // allocates only past the most jobs ever queued at once
    }
    wake_.notify_all();
    work_on(job);  // the calling thread takes indices too; its counters count where they are
    std::unique_lock lock(mutex_);
    std::erase(jobs_, &job);  // helpers that have not joined yet will not
    done_.wait(lock, [&] { return job.helpers_running == 0; });
    counters() += job.helper_counters;
    if (job.error) std::rethrow_exception(job.error);
  }

  ~Pool() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
  }

 private:
  void work() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
      if (stopping_) return;
      Job& job = *jobs_.front();
      if (++job.helpers_joined >= job.helpers_wanted) jobs_.erase(jobs_.begin());
      ++job.helpers_running;
      lock.unlock();
      const SimulationCounters before = counters();
      work_on(job);
      const SimulationCounters added = counters() - before;
      lock.lock();
      job.helper_counters += added;
      if (--job.helpers_running == 0) done_.notify_all();
    }
  }

  void work_on(Job& job) {
    for (;;) {
      const std::size_t i = job.next.fetch_add(1);
      if (i >= job.count || job.failed.load()) return;
      try {
        (*job.body)(i);
      } catch (...) {
        std::lock_guard lock(mutex_);
        if (!job.error) job.error = std::current_exception();
        job.failed = true;
      }
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::vector<Job*> jobs_;  // oldest first; a vector keeps its memory (a deque frees and allocates blocks)
  std::vector<std::thread> workers_;
  bool stopping_ = false;
};

}  // namespace

void parallel_for(std::size_t count, int threads, IndexBody body) {
  if (threads <= 1 || count <= 1) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  Pool::instance().run(count, threads, body);
}

}  // namespace glass
