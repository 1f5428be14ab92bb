#include "fluid/gsl_guard.hpp"

#include <gsl/gsl_errno.h>

namespace sedrans::fluid {
GslHandlerOff::GslHandlerOff() : previous_(gsl_set_error_handler_off()) {}
GslHandlerOff::~GslHandlerOff() { gsl_set_error_handler(previous_); }
}  // namespace sedrans::fluid
