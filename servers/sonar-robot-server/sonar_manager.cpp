// sonar_manager.cpp — SonarManager.
#include "sonar_manager.hpp"

#include <cmath>

namespace servers {

void SonarManager::initialize(const SessionInfo& s) {
  sonars_ = moves_ = 0;
  log->info("client {}: the robot is {} from the wall", s.number, format_real(robot_.distance()));
}

Response SonarManager::service(const Action& a, const SessionInfo& s) {
  Response r;
  if (a.name == "sonar-request!") {
    if (!a.args.empty()) {
      log->warn("client {}: ignoring {}: sonar-request! takes no arguments", s.number,
                abbreviate(a.text()));
      return r;
    }
    ++sonars_;
    double d = robot_.sonar();
    std::string reply = to_text(Datum::list({Datum::symbol("sonar-response!"), Datum::real(d)}));
    log->info("client {}: sonar-request! -> {} (true distance {})", s.number, reply,
              format_real(robot_.distance()));
    r.replies.push_back(std::move(reply));
    r.delay = action_time_;
    return r;
  }
  if (a.name == "move!") {
    if (a.args.size() != 1 || !a.args[0].is_number() || !std::isfinite(a.args[0].number)) {
      log->warn("client {}: ignoring {}: move! takes one finite number", s.number,
                abbreviate(a.text()));
      return r;
    }
    if (std::abs(a.args[0].number) > kMaxMove) {
      log->warn("client {}: ignoring {}: a move is at most {} units", s.number,
                abbreviate(a.text()), format_real(kMaxMove));
      return r;
    }
    ++moves_;
    double asked = a.args[0].number;
    double moved = robot_.move(asked);
    log->info("client {}: {}: moved {}, now {} from the wall{}", s.number, abbreviate(a.text()),
              format_real(moved), format_real(robot_.distance()),
              robot_.distance() == 0 ? " (it is against the wall)" : "");
    r.delay = action_time_;
    return r;
  }
  log->warn("client {}: ignoring unknown action {} (this robot knows sonar-request! and move!)",
            s.number, abbreviate(a.text()));
  return r;
}

void SonarManager::finalize(const SessionInfo& s, std::string_view) {
  log->info("client {}: {} sonar request{}, {} move{}; final distance {}", s.number, sonars_,
            sonars_ == 1 ? "" : "s", moves_, moves_ == 1 ? "" : "s",
            format_real(robot_.distance()));
}

}  // namespace servers
