#pragma once
// Letting go of large things off the UI thread. At 1M vertices a model snapshot or a finished
// job's results are a few hundred megabytes, and freeing them costs the UI thread 20-60 ms
// (the pages go back to the system): the last reference is handed here instead, and a thread
// of its own drops it. Owned by the viewer state, which waits for it when it goes.
#include <memory>

namespace skin::app {

class OffThreadRelease {
 public:
  OffThreadRelease();
  ~OffThreadRelease();  // drops what is queued, then stops
  OffThreadRelease(OffThreadRelease&&) noexcept;
  OffThreadRelease& operator=(OffThreadRelease&&) noexcept;

  // Drops `p` on the release thread (what it points to is destroyed there when this was the
  // last reference; the thread starts on first use).
  void release(std::shared_ptr<const void> p);
  // Waits until everything handed over so far is dropped (tests).
  void drain();

 private:
  struct Queue;
  std::unique_ptr<Queue> queue_;
};

// Owns a finished job (or anything large) for the rest of a scope, then hands it over: however
// the scope ends, the last reference is the release thread's.
template <class T>
class Releasing {
 public:
  Releasing(OffThreadRelease& to, std::shared_ptr<T> p) : to_(to), p_(std::move(p)) {}
  ~Releasing() { to_.release(std::move(p_)); }
  Releasing(const Releasing&) = delete;
  Releasing& operator=(const Releasing&) = delete;
  T* operator->() const { return p_.get(); }
  T& operator*() const { return *p_; }

 private:
  OffThreadRelease& to_;
  std::shared_ptr<T> p_;
};

}  // namespace skin::app
