#include "planner/decide/ego_frame.h"

namespace ddp::planner {

EgoFrame::EgoFrame(const PlanningProblem& problem) : original_(&problem), offset_(problem.ego.s) {
  if (offset_ == 0.0) return;
  shifted_ = std::make_unique<PlanningProblem>(problem);
  shifted_->ego.s = 0.0;
  for (Future& f : shifted_->futures) {
    for (StObstacle& o : f.obstacles) {
      for (BandSample& b : o.samples) {
        b.s_lo -= offset_;
        b.s_hi -= offset_;
      }
    }
  }
}

void EgoFrame::ToPath(BranchTrajectory* trajectory) const {
  if (offset_ == 0.0) return;
  // step 0 (0 in the frame) comes back as exactly the measured ego.s
  trajectory->s.array() += offset_;
}

void EgoFrame::ToEgo(BranchTrajectory* trajectory) const {
  if (offset_ == 0.0) return;
  trajectory->s.array() -= offset_;
}

void EgoFrame::ToPath(std::vector<PlanBranch>* branches) const {
  for (PlanBranch& b : *branches) ToPath(&b.trajectory);
}

}  // namespace ddp::planner
