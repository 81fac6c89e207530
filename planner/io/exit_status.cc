#include "planner/io/exit_status.h"

#include <exception>
#include <stdexcept>
#include <string>

#include "planner/core/input_error.h"

namespace ddp::planner {

ExitReport ReportCurrentException() {
  try {
    throw;
  } catch (const InputError& e) {
    return {kExitBadInput, e.what()};
  } catch (const std::logic_error& e) {  // a precondition inside a library: only a bug breaks it
    return {kExitInternalError, std::string("internal error: ") + e.what() + kInternalErrorAdvice};
  } catch (const std::exception& e) {
    return {kExitFailure, e.what()};
  } catch (...) {
    return {kExitInternalError,
            std::string("internal error: an exception that is not a std::exception") +
                kInternalErrorAdvice};
  }
}

}  // namespace ddp::planner
