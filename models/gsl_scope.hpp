#pragma once
// Scoped switch-off of GSL's default error handler (which calls abort()), so
// that the .cpp files of models/ can turn a GSL status code into a C++
// exception. Not a physical law. GSL-free on purpose: the handler type is
// spelled out instead of including <gsl/gsl_errno.h>.
//
// The handler is process-global state in GSL; the guard restores the
// previous handler on scope exit. Not thread-safe against another thread
// changing the handler at the same time.

namespace sedrans::models::detail {

class GslErrorsOff {
 public:
  using Handler = void(const char* reason, const char* file, int line, int gsl_errno);
  GslErrorsOff();
  ~GslErrorsOff();
  GslErrorsOff(const GslErrorsOff&) = delete;
  GslErrorsOff& operator=(const GslErrorsOff&) = delete;

 private:
  Handler* previous_;
};

}  // namespace sedrans::models::detail
