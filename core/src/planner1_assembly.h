#pragma once
// Planner 1's segments along the runs of grasp types: the transits between grasps (the bar
// fixed), the transfers along each run as closed chains of the run's type. Internal to the core.

#include "dualarm/plan.h"
#include "dualarm/plan_context.h"
#include "dualarm/planner1.h"
#include "dualarm/scene.h"
#include "dualarm/validity.h"
#include "planner1_grasps.h"
#include "planner1_regrasps.h"

#include <vector>

namespace dualarm::planner1 {

// What building the segments along the runs found.
struct Assembly {
  bool ok = false;
  Switch failed{};             // the change of grasp whose transit was not found
  const char* purpose = "";    // what that transit was for, for a person: "for a regrasp"
  Pose failed_at{};            // the bar's pose during it
  long failed_expansions = 0;  // its transit nodes expanded
  long expansions = 0;         // transit nodes expanded, all transits
};

// The plan's segments: a two-arm transit from the start arms to the first run's grasp, a
// transfer along each run with transits between them (one arm when only its elbow changes), and
// a last transit to the goal arms. Each segment starts where the one before ended. `poses` and
// `sets` are the bar path's.
Assembly assemble(const Scene& scene, const ArmsModel& arms, const Validity& validity,
                  const std::vector<Pose>& poses, const std::vector<GraspSet>& sets,
                  const std::vector<Run>& runs, const Planner1Settings& settings,
                  PlanContext& context, std::vector<PlanSegment>& segments);

}  // namespace dualarm::planner1
