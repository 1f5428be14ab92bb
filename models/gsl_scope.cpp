#include "models/gsl_scope.hpp"

#include <gsl/gsl_errno.h>

namespace sedrans::models::detail {

GslErrorsOff::GslErrorsOff() : previous_(gsl_set_error_handler_off()) {}
GslErrorsOff::~GslErrorsOff() { gsl_set_error_handler(previous_); }

}  // namespace sedrans::models::detail
