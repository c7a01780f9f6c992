#pragma once
// A vector that keeps its first N elements inside itself and moves to the heap only beyond
// them, for the many short lists the hot paths make: a vertex's influences (a handful, 8 at
// most unless a file or a command asks for more). A brush dab at 1M vertices copies tens of
// thousands of such lists; with std::vector each copy was a malloc and a free, which cost more
// than the painting itself (and left the allocator slow for everything after it).
//
// Only for trivially copyable elements: copies are memcpy and nothing is destroyed. The
// interface is the part of std::vector's that the lists use.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <iterator>
#include <new>
#include <type_traits>

namespace skin {

template <typename T, size_t N>
class SmallVector {
  static_assert(std::is_trivially_copyable_v<T>, "SmallVector holds trivially copyable elements only");
  static_assert(N > 0);

 public:
  using value_type = T;
  using size_type = size_t;
  using iterator = T*;
  using const_iterator = const T*;
  using reference = T&;
  using const_reference = const T&;

  SmallVector() = default;
  SmallVector(std::initializer_list<T> items) { assign(items.begin(), items.end()); }
  template <typename It, typename = typename std::iterator_traits<It>::iterator_category>
  SmallVector(It first, It last) {
    assign(first, last);
  }
  explicit SmallVector(size_t n, const T& value = T()) { resize(n, value); }
  SmallVector(const SmallVector& other) { assign(other.begin(), other.end()); }
  SmallVector(SmallVector&& other) noexcept { take(other); }
  SmallVector& operator=(const SmallVector& other) {
    if (this != &other) assign(other.begin(), other.end());
    return *this;
  }
  SmallVector& operator=(SmallVector&& other) noexcept {
    if (this != &other) {
      release();
      take(other);
    }
    return *this;
  }
  SmallVector& operator=(std::initializer_list<T> items) {
    assign(items.begin(), items.end());
    return *this;
  }
  ~SmallVector() { release(); }

  template <typename It>
  void assign(It first, It last) {
    const size_t n = static_cast<size_t>(std::distance(first, last));
    size_ = 0;
    reserve(n);
    std::copy(first, last, data());
    size_ = n;
  }

  T* data() { return heap_ ? heap_ : std::launder(reinterpret_cast<T*>(inline_)); }
  const T* data() const { return heap_ ? heap_ : std::launder(reinterpret_cast<const T*>(inline_)); }
  iterator begin() { return data(); }
  iterator end() { return data() + size_; }
  const_iterator begin() const { return data(); }
  const_iterator end() const { return data() + size_; }
  const_iterator cbegin() const { return begin(); }
  const_iterator cend() const { return end(); }

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  size_t capacity() const { return heap_ ? capacity_ : N; }

  T& operator[](size_t i) { return data()[i]; }
  const T& operator[](size_t i) const { return data()[i]; }
  T& front() { return data()[0]; }
  const T& front() const { return data()[0]; }
  T& back() { return data()[size_ - 1]; }
  const T& back() const { return data()[size_ - 1]; }

  void reserve(size_t n) {
    if (n <= capacity()) return;
    T* grown = static_cast<T*>(std::malloc(n * sizeof(T)));
    if (!grown) throw std::bad_alloc();
    if (size_) std::memcpy(static_cast<void*>(grown), data(), size_ * sizeof(T));
    std::free(heap_);
    heap_ = grown;
    capacity_ = n;
  }
  void clear() { size_ = 0; }
  void resize(size_t n, const T& value = T()) {
    reserve(n);
    for (size_t i = size_; i < n; ++i) data()[i] = value;
    size_ = n;
  }
  void push_back(const T& value) {
    if (size_ == capacity()) {
      const T copy = value;  // `value` may live in this vector
      reserve(capacity() * 2);
      data()[size_++] = copy;
      return;
    }
    data()[size_++] = value;
  }
  template <typename... Args>
  T& emplace_back(Args&&... args) {
    push_back(T{std::forward<Args>(args)...});
    return back();
  }
  void pop_back() { --size_; }

  iterator insert(const_iterator pos, const T& value) {
    const size_t at = static_cast<size_t>(pos - begin());
    const T copy = value;
    if (size_ == capacity()) reserve(capacity() * 2);
    T* d = data();
    std::memmove(static_cast<void*>(d + at + 1), d + at, (size_ - at) * sizeof(T));
    d[at] = copy;
    ++size_;
    return d + at;
  }
  iterator erase(const_iterator first, const_iterator last) {
    T* d = data();
    const size_t from = static_cast<size_t>(first - d), to = static_cast<size_t>(last - d);
    std::memmove(static_cast<void*>(d + from), d + to, (size_ - to) * sizeof(T));
    size_ -= to - from;
    return d + from;
  }
  iterator erase(const_iterator pos) { return erase(pos, pos + 1); }

  friend bool operator==(const SmallVector& a, const SmallVector& b) {
    return a.size_ == b.size_ && std::equal(a.begin(), a.end(), b.begin());
  }
  friend bool operator!=(const SmallVector& a, const SmallVector& b) { return !(a == b); }

 private:
  void release() {
    std::free(heap_);
    heap_ = nullptr;
    capacity_ = 0;
    size_ = 0;
  }
  // Takes other's elements: its heap block when it has one, a copy of its inline ones otherwise.
  void take(SmallVector& other) {
    size_ = other.size_;
    if (other.heap_) {
      heap_ = other.heap_;
      capacity_ = other.capacity_;
      other.heap_ = nullptr;
      other.capacity_ = 0;
    } else {
      std::memcpy(static_cast<void*>(inline_), other.inline_, size_ * sizeof(T));
    }
    other.size_ = 0;
  }

  alignas(T) unsigned char inline_[N * sizeof(T)];
  T* heap_ = nullptr;  // null while the elements fit inline
  uint32_t size_ = 0;
  uint32_t capacity_ = 0;  // of heap_
};

}  // namespace skin
