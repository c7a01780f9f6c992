#pragma once
// Errors as values at module edges: a Result holds a value or an Error that says
// what went wrong and where (file and JSON path), never an exception.
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace skin {

struct Error {
  std::string message;  // full, readable: "CesiumMan.gltf: skins[0].inverseBindMatrices: ..."
};

// Non-fatal findings that travel beside a result (shown by the CLI and later the UI log).
struct Warnings {
  std::vector<std::string> items;
  void add(std::string w) { items.push_back(std::move(w)); }
  bool empty() const { return items.empty(); }
};

template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}
  Result(Error e) : v_(std::move(e)) {}
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() { return std::get<0>(v_); }
  const T& value() const { return std::get<0>(v_); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() { return value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

struct Ok {};
using Status = Result<Ok>;

}  // namespace skin
