#pragma once
// GSL's default error handler aborts the process. The fluid solvers check
// every GSL return code and throw typed errors instead, so each GSL-calling
// solve switches the handler off for its scope and restores the previous one
// on exit (same policy as models/gsl_scope.hpp). GSL's handler is process
// state: not safe against another thread changing it at the same time.
namespace sedrans::fluid {

class GslHandlerOff {
 public:
  using Handler = void(const char* reason, const char* file, int line, int gsl_errno);
  GslHandlerOff();
  ~GslHandlerOff();
  GslHandlerOff(const GslHandlerOff&) = delete;
  GslHandlerOff& operator=(const GslHandlerOff&) = delete;

 private:
  Handler* previous_;
};

}  // namespace sedrans::fluid
