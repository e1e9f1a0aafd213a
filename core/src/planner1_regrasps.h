#pragma once
// Where Planner 1's regrasps go along the bar path: runs of one grasp type over the steps, the
// fewest of them, placed at the runs' ends (the paper) or where the arms have room. Internal to
// the core.

#include "planner1_grasps.h"

#include <vector>

namespace dualarm::planner1 {

// One stretch of the bar path held with one grasp type: poses from..to.
struct Run {
  int type = 0;
  int from = 0;
  int to = 0;
};

// The paper's post-processing: from the first configuration, the type with the longest run of
// continuation (ties: lowest type); at its end, the longest run among the types continuing from
// there, and so on. Greedy farthest reach, which minimises the number of regrasps. `continues`
// holds, per step of the path, the types continuing over it; empty when a step has none.
std::vector<Run> runs_to_ends(const std::vector<TypeMask>& continues);

// A change of grasp at path pose `pose` from type `from` to type `to`; -1 stands for the scene's
// start arms (as `from`, at pose 0) and for its goal arms (as `to`, at the last pose).
struct Switch {
  int pose = 0;
  int from = -1;
  int to = -1;
  bool operator==(const Switch&) const = default;
};

// The same fewest regrasps, each placed where its transit is easy: a regrasp from type a to b at
// a pose costs (1 + how far apart they are) / (the smaller of their clearances), and dynamic
// programming over (step, type) minimises (regrasps, total cost). Long, narrow transits are the
// slow ones to search. `sets` are the grasp sets of the path's poses, their clearances known.
// `forbidden` switches (transits found impossible) are never chosen.
std::vector<Run> runs_with_room(const ArmsModel& m, const std::vector<TypeMask>& continues,
                                const std::vector<GraspSet>& sets,
                                const std::vector<Switch>& forbidden);

}  // namespace dualarm::planner1
