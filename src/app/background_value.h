#pragma once
// A value computed on a thread of its own from data the work owns (a snapshot, copies): done()
// polls, take() moves it out once done. For the viewer's smaller preparations that need no
// progress or cancel (the heavy jobs have their own classes with both).
#include <atomic>
#include <functional>
#include <thread>
#include <utility>

namespace skin::app {

template <class T>
class BackgroundValue {
 public:
  explicit BackgroundValue(std::function<T()> work)
      : thread_([this, w = std::move(work)] {
          value_ = w();
          done_.store(true);
        }) {}
  ~BackgroundValue() { wait(); }
  BackgroundValue(const BackgroundValue&) = delete;
  BackgroundValue& operator=(const BackgroundValue&) = delete;

  bool done() const { return done_.load(); }
  void wait() {
    if (thread_.joinable()) thread_.join();
  }
  // Waits, then moves the value out.
  T take() {
    wait();
    return std::move(value_);
  }

 private:
  T value_{};
  std::atomic<bool> done_{false};
  std::thread thread_;  // last: it starts once the members it writes exist
};

}  // namespace skin::app
