// Adds tree_ipm to the QP registry. The symbol is C-named and kept by the linker through
// ddplan_planner's link option (--undefined), so the registrar runs in every binary that links
// the planner, though nothing calls into this file.

#include <memory>

#include "planner/qp/qp_registry.h"
#include "planner/qp/tree_ipm/tree_ipm_qp_solver.h"

extern "C" {
extern const bool ddplan_qp_tree_ipm_registered;
const bool ddplan_qp_tree_ipm_registered = ddp::planner::RegisterQpSolver(
    "tree_ipm", [] { return std::make_unique<ddp::planner::TreeIpmQpSolver>(); });
}
