#pragma once
// Expected failures (bad files, missing GPU features) travel as values; broken contracts
// inside the program are asserts. An Error names the file, the place in it and the reason,
// so every tool can print the same one-line `error: <file>: <place>: <reason>`.

#include <string>
#include <utility>
#include <variant>

namespace tarn {

struct Error {
  std::string file;    // path as the user gave it (may be empty for errors not about a file)
  std::string place;   // field path (`water.surfaces[0].level_m`), pixel, line/column...
  std::string reason;  // what is wrong, in words

  // "file: place: reason", skipping empty parts.
  std::string message() const;
};

// A value or an Error. Deliberately small: C++20 has no std::expected.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}
  Result(Error error) : state_(std::move(error)) {}

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<T>(state_); }
  const T& value() const& { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const { return std::get<Error>(state_); }

 private:
  std::variant<T, Error> state_;
};

struct Ok {};
using Status = Result<Ok>;

}  // namespace tarn
