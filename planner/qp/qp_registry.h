#pragma once

/// @file
/// The backends of the multi-future QP by name. Backends add themselves (a static registrar
/// in each backend's library, kept in every binary that links that library), so the seam in
/// qp_solver.h and everything above it never names one: a car build without Ipopt simply
/// does not link `ddplan_qp_ipopt`, and "ipopt" is then not a valid name.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planner/qp/qp_solver.h"

namespace ddp::planner {

/// Makes a fresh backend instance (each planning loop owns its own: backends keep workspaces).
using QpSolverFactory = std::function<std::unique_ptr<QpSolver>()>;

/// The backend used when none is named: the structured interior-point method.
inline constexpr const char* kDefaultQpSolver = "tree_ipm";

/// Adds a backend under `name`. Returns true, so a backend can register from a static
/// initializer. Throws std::logic_error when the name is taken.
bool RegisterQpSolver(const std::string& name, QpSolverFactory factory);

/// Names of the registered backends: the default first (when registered), then the rest by name.
std::vector<std::string> QpSolverNames();

/// The registered default, or the first name when the default is not linked in.
std::string DefaultQpSolverName();

/// Creates a backend by name (empty: DefaultQpSolverName()); an unknown name (a user's --solver)
/// throws InputError naming the valid choices.
std::unique_ptr<QpSolver> MakeQpSolver(const std::string& name);

}  // namespace ddp::planner
