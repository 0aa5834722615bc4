// test_sonar.cpp — units of the noise model, the sonar robot and its manager.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "datum_reader.hpp"
#include "log.hpp"
#include "noise.hpp"
#include "sonar_manager.hpp"
#include "sonar_robot.hpp"

using namespace servers;

namespace {

struct Stats {
  double mean = 0, sd = 0;
};

template <class F>
Stats sample(int n, F f) {
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    double x = f();
    sum += x;
    sum2 += x * x;
  }
  Stats s;
  s.mean = sum / n;
  s.sd = std::sqrt(sum2 / n - s.mean * s.mean);
  return s;
}

Action action(const std::string& text) {
  ActionLine l = parse_action_line(text);
  REQUIRE(l.kind == ActionLine::Kind::Action);
  return l.action;
}

}  // namespace

TEST_CASE("a seed gives the same noise every time", "[noise]") {
  Noise a(42), b(42), c(43);
  std::vector<double> xa, xb, xc;
  for (int i = 0; i < 10; ++i) {
    xa.push_back(a.gaussian(0, 1));
    xb.push_back(b.gaussian(0, 1));
    xc.push_back(c.gaussian(0, 1));
  }
  CHECK(xa == xb);
  CHECK(xa != xc);
}

TEST_CASE("uniform samples lie strictly inside (0, 1)", "[noise]") {
  Noise n(1);
  for (int i = 0; i < 100000; ++i) {
    double u = n.uniform();
    REQUIRE(u > 0);
    REQUIRE(u < 1);
  }
}

TEST_CASE("gaussian samples have the mean and deviation asked for", "[noise]") {
  Noise n(7);
  Stats s = sample(200000, [&] { return n.gaussian(3.0, 0.5); });
  CHECK(s.mean == Approx(3.0).margin(0.01));
  CHECK(s.sd == Approx(0.5).margin(0.01));
  CHECK(n.gaussian(2.0, 0.0) == 2.0);
}

TEST_CASE("the sonar's deviation is max(0.01, distance/100)", "[sonar]") {
  CHECK(SonarRobot::sonar_sd(7.26) == Approx(0.0726));
  CHECK(SonarRobot::sonar_sd(0.5) == 0.01);
  CHECK(SonarRobot::move_sd(-2.0) == Approx(0.2));
  Noise n(11);
  SonarRobot r(n);
  CHECK(r.distance() == SonarRobot::kStartDistance);
  Stats s = sample(100000, [&] { return r.sonar(); });
  CHECK(s.mean == Approx(7.26).margin(0.002));
  CHECK(s.sd == Approx(0.0726).margin(0.002));
  CHECK(r.distance() == 7.26);  // reading does not move the robot
}

TEST_CASE("moves are noisy with deviation |x|/10 and stop at the wall", "[sonar]") {
  Noise n(5);
  Stats s = sample(100000, [&] {
    SonarRobot r(n, 10.0);
    r.move(2.0);
    return 10.0 - r.distance();
  });
  CHECK(s.mean == Approx(2.0).margin(0.005));
  CHECK(s.sd == Approx(0.2).margin(0.005));
  SonarRobot r(n, 1.0);
  double moved = r.move(5.0);
  CHECK(r.distance() == 0.0);
  CHECK(moved == 1.0);
  CHECK(r.sonar() >= 0.0);
  r.move(-3.0);   // away from the wall
  CHECK(r.distance() > 2.0);
}

TEST_CASE("the manager answers sonar requests after the action's time, and moves silently",
          "[sonar]") {
  Logger log("test");
  log.set_quiet(true);
  Noise n(3);
  SonarRobot robot(n);
  SonarManager m(robot, std::chrono::milliseconds(500));
  m.log = &log;
  SessionInfo s{1, "peer"};
  m.initialize(s);

  Response r = m.service(action("sonar-request!"), s);
  REQUIRE(r.replies.size() == 1);
  CHECK(r.delay == std::chrono::milliseconds(500));
  ActionLine reply = parse_action_line(r.replies[0]);
  REQUIRE(reply.kind == ActionLine::Kind::Action);
  CHECK(reply.action.name == "sonar-response!");
  REQUIRE(reply.action.args.size() == 1);
  CHECK(std::abs(reply.action.args[0].number - 7.26) < 5 * 0.0726);
  CHECK(reply.action.args[0].text.find('.') != std::string::npos);

  r = m.service(action("(move! 2.26)"), s);
  CHECK(r.replies.empty());
  CHECK(r.delay == std::chrono::milliseconds(500));
  CHECK(std::abs(robot.distance() - 5.0) < 5 * 0.226);

  CHECK(m.service(action("(move!)"), s).replies.empty());
  CHECK(m.service(action("(move! far)"), s).replies.empty());
  CHECK(m.service(action("(move! +inf.0)"), s).replies.empty());
  CHECK(m.service(action("(move! -1e308)"), s).delay.count() == 0);
  CHECK(m.service(action("(fly!)"), s).delay.count() == 0);
  CHECK(m.service(action("(sonar-request! 3)"), s).replies.empty());
  CHECK(m.sonar_requests() == 1);
  CHECK(m.moves() == 1);
}
