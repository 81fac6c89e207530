// Adds ipopt to the QP registry. The symbol is C-named and kept by the linker through
// ddplan_qp_ipopt's link option (--undefined), so linking the library is all a binary does.

#include <memory>

#include "planner/qp/ipopt/ipopt_qp_solver.h"
#include "planner/qp/qp_registry.h"

extern "C" {
extern const bool ddplan_qp_ipopt_registered;
const bool ddplan_qp_ipopt_registered = ddp::planner::RegisterQpSolver(
    "ipopt", [] { return std::make_unique<ddp::planner::IpoptQpSolver>(); });
}
