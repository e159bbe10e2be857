// Building a team of agent controllers for a scenario, and team-wide
// measures over their maps. Used by both engines.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

#include "agent/controller.h"
#include "launcher/sim/mission.h"
#include "launcher/sim/scenario.h"
#include "world/grid.h"

namespace antsar {

// The iAA-B prior n0(cell) = B (RSSI_max - RSSI(cell)) / (RSSI_max - RSSI_min)
// over open cells (0 on walls), indexed by grid index.
std::vector<float> beacon_prior(const Grid& grid, const Eigen::ArrayXXd& beacon, double b);

// The controller config of agent `id`: what the scenario says plus what the
// world tells it (the grid size and base; iAA-B gets the prior).
AgentConfig agent_config(const Scenario& s, int width, int height, Cell base, int id,
                         std::shared_ptr<const std::vector<float>> prior);

// The in-process team. Its maps share one compact layout of the grid's
// open cells (plain_layout: 8 x 8 tiles instead) and start 16-bit (wide_maps:
// 32-bit).
std::vector<AgentController> make_team(const Scenario& s, const Grid& grid, const Eigen::ArrayXXd& beacon,
                                       bool wide_maps = false, bool plain_layout = false);

// The relay's questions answered by the controllers themselves (each from
// its own map): how both engines' agents compute what they report.
class ControllerReports : public AgentReports {
 public:
  // agent(id) gives the controller of agent `id` (nullptr: not here); the
  // controllers it gives must outlive their use here.
  explicit ControllerReports(std::function<AgentController*(int)> agent) : agent_(std::move(agent)) {}
  int home_distance(int id) const override;
  std::optional<Point> relay_point(int id) const override;

 private:
  std::function<AgentController*(int)> agent_;
};

// The limits and readings of a scenario's mission.
MissionLimits mission_limits(const Scenario& s);

// Share of open cells marked in `known` (one flag per grid index).
double known_share(const std::vector<uint8_t>& known, const Grid& grid);

}  // namespace antsar
