#include "app/off_thread_release.h"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace skin::app {

struct OffThreadRelease::Queue {
  std::mutex mutex;
  std::condition_variable wake, idle;
  std::deque<std::shared_ptr<const void>> items;
  bool busy = false, stop = false;
  std::thread thread;

  ~Queue() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      stop = true;
    }
    wake.notify_one();
    if (thread.joinable()) thread.join();
  }

  void run() {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      wake.wait(lock, [&] { return stop || !items.empty(); });
      while (!items.empty()) {
        std::shared_ptr<const void> p = std::move(items.front());
        items.pop_front();
        busy = true;
        lock.unlock();
        p.reset();  // the free, outside the lock
        lock.lock();
        busy = false;
      }
      idle.notify_all();
      if (stop) return;
    }
  }
};

OffThreadRelease::OffThreadRelease() : queue_(std::make_unique<Queue>()) {}
OffThreadRelease::~OffThreadRelease() = default;
OffThreadRelease::OffThreadRelease(OffThreadRelease&&) noexcept = default;
OffThreadRelease& OffThreadRelease::operator=(OffThreadRelease&&) noexcept = default;

void OffThreadRelease::release(std::shared_ptr<const void> p) {
  if (!p) return;
  if (!queue_) queue_ = std::make_unique<Queue>();  // moved from, and used again
  Queue& q = *queue_;
  {
    std::lock_guard<std::mutex> lock(q.mutex);
    q.items.push_back(std::move(p));
    if (!q.thread.joinable()) q.thread = std::thread([&q] { q.run(); });
  }
  q.wake.notify_one();
}

void OffThreadRelease::drain() {
  if (!queue_) return;
  Queue& q = *queue_;
  std::unique_lock<std::mutex> lock(q.mutex);
  q.idle.wait(lock, [&] { return q.items.empty() && !q.busy; });
}

}  // namespace skin::app
