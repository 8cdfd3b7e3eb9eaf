// A value-carrying result for module boundaries: either a T or an Error that says what went wrong
// and where. (std::expected is C++23; this is the small subset fiatlux needs.)
#pragma once

#include <string>
#include <utility>
#include <variant>

#include "common/location.h"

namespace fiatlux {

// Error kinds map onto the CLI's exit codes: Usage and Input are the user's (exit 2), Internal is
// ours (exit 3).
enum class ErrorKind { Usage, Input, Internal, Unavailable };

struct Error {
  ErrorKind kind = ErrorKind::Input;
  std::string message;  // one sentence, no trailing newline
  Location where;       // empty file when the error has no position
  std::string hint;     // what to do about it; may be empty

  // "file:line:col: error: message" (or just "error: message"), then the hint on its own line.
  std::string format() const;
};

inline Error make_error(ErrorKind kind, std::string message, Location where = {},
                        std::string hint = {}) {
  return Error{kind, std::move(message), std::move(where), std::move(hint)};
}

template <typename T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : v_(std::move(value)) {}      // NOLINT: implicit by design
  Expected(Error error) : v_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

// For operations that return nothing on success.
struct Unit {};
using Status = Expected<Unit>;
inline Status ok_status() { return Unit{}; }

}  // namespace fiatlux
