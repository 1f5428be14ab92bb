#pragma once
// Typed errors of sedrans. Library code throws; only main() catches.
// InputError: the user's input is wrong (names file, key, value, range, fix).
// NumericalError: a computation failed or went out of its domain (names the
// step, particle, cell or solver that failed and the likely cause).
#include <stdexcept>
#include <string>

namespace sedrans {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sedrans
