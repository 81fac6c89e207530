#include "planner/qp/qp_registry.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

#include "planner/core/input_error.h"

namespace ddp::planner {

namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, QpSolverFactory> factories;
};

// constructed on first use: backends register from static initializers of other files
Registry& Instance() {
  static Registry registry;
  return registry;
}

}  // namespace

bool RegisterQpSolver(const std::string& name, QpSolverFactory factory) {
  Registry& r = Instance();
  const std::lock_guard<std::mutex> lock(r.mutex);
  if (!r.factories.emplace(name, std::move(factory)).second) {
    throw std::logic_error("QP backend '" + name + "' registered twice");
  }
  return true;
}

std::vector<std::string> QpSolverNames() {
  Registry& r = Instance();
  const std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> names;
  if (r.factories.count(kDefaultQpSolver)) names.push_back(kDefaultQpSolver);
  for (const auto& [name, factory] : r.factories) {
    if (name != kDefaultQpSolver) names.push_back(name);
  }
  return names;
}

std::string DefaultQpSolverName() {
  const std::vector<std::string> names = QpSolverNames();
  if (names.empty()) throw std::logic_error("no QP backend is linked in");
  return names.front();
}

std::unique_ptr<QpSolver> MakeQpSolver(const std::string& name) {
  const std::string chosen = name.empty() ? DefaultQpSolverName() : name;
  QpSolverFactory factory;
  {
    Registry& r = Instance();
    const std::lock_guard<std::mutex> lock(r.mutex);
    const auto it = r.factories.find(chosen);
    if (it != r.factories.end()) factory = it->second;
  }
  if (!factory) {
    std::string valid;
    for (const std::string& n : QpSolverNames()) valid += (valid.empty() ? "" : ", ") + n;
    throw InputError("unknown QP solver '" + chosen + "' (valid: " + valid + ")");
  }
  return factory();
}

}  // namespace ddp::planner
