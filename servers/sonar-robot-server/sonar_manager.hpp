// sonar_manager.hpp — the robot manager of the sonar robot: actions in, sonar readings out.
#pragma once

#include <chrono>

#include "action_server.hpp"
#include "sonar_robot.hpp"

namespace servers {

// Serves the protocol of the book's Figure 11.4 program: the client sends
// `sonar-request!` and `(move! x)`, one per line; a sonar request is answered,
// after the action's duration, with `(sonar-response! d)`; a move is not
// answered. Anything else is logged and ignored. The robot stays where it is
// from one session to the next, as a real robot would.
class SonarManager : public ActionHandler {
 public:
  static constexpr double kMaxMove = 1e6;   // longer moves are refused (the robot is on a line)

  SonarManager(SonarRobot& robot, std::chrono::milliseconds action_time)
      : robot_(robot), action_time_(action_time) {}

  void initialize(const SessionInfo& s) override;
  Response service(const Action& a, const SessionInfo& s) override;
  void finalize(const SessionInfo& s, std::string_view how) override;

  int sonar_requests() const { return sonars_; }
  int moves() const { return moves_; }

 private:
  SonarRobot& robot_;
  std::chrono::milliseconds action_time_;
  int sonars_ = 0, moves_ = 0;
};

}  // namespace servers
