// render.cpp — frames_for and render.
#include "render.hpp"

#include <fmt/format.h>

namespace servers {

namespace {
const char* kBlue = "\x1b[1;34m";
const char* kRed = "\x1b[1;31m";
const char* kYellow = "\x1b[1;33m";
const char* kCar = "\x1b[1;30;43m";
const char* kReset = "\x1b[0m";
}  // namespace

std::vector<Frame> frames_for(const Elevator& before, const ElevatorAction& a, double speed) {
  const double step = 1.0 / speed;
  std::vector<Frame> frames;
  Frame f;
  f.car = before.floor();
  f.buttons = before.buttons();
  f.seconds = step;
  if (a.kind == ElevatorAction::Kind::Turnoff) {
    f.highlight = a.floor;
    f.status = fmt::format("{}: turning off the button of floor {}", a.text, a.floor);
    frames.push_back(f);
    f.highlight = 0;
    f.buttons.erase(a.floor);
    f.status = fmt::format("{}: done", a.text);
    f.completes = true;
    frames.push_back(f);
    return frames;
  }
  const int dir = a.kind == ElevatorAction::Kind::Up ? 1 : -1;
  const char* going = dir > 0 ? "going up" : "going down";
  for (int floor = before.floor(); floor != a.floor; floor += dir) {
    f.car = floor;
    f.status = fmt::format("{}: {}, at floor {}", a.text, going, floor);
    frames.push_back(f);
  }
  f.car = a.floor;
  f.status = fmt::format("{}: arrived at floor {}", a.text, a.floor);
  f.completes = true;
  frames.push_back(f);
  return frames;
}

int render_rows(int floors) { return floors + 5; }
int render_columns() { return 60; }

std::vector<std::string> render(int floors, const Frame& f, const std::string& help, bool color) {
  auto paint = [color](const char* code, const std::string& s) {
    return color ? fmt::format("{}{}{}", code, s, kReset) : s;
  };
  std::vector<std::string> lines;
  lines.push_back(paint("\x1b[1m", "  ERGO elevator"));
  lines.push_back("         +-----+");
  for (int floor = floors; floor >= 1; --floor) {
    std::string number = paint(kBlue, fmt::format("{:>4}", floor));
    std::string button = " ";
    if (floor == f.highlight)
      button = paint(kYellow, "o");
    else if (f.buttons.count(floor))
      button = paint(kRed, "o");
    std::string car = floor == f.car ? paint(kCar, fmt::format("[{:^3}]", floor)) : "     ";
    lines.push_back(fmt::format("{}   {} |{}|", number, button, car));
  }
  lines.push_back("         +-----+");
  lines.push_back(fmt::format("  {}", f.status));
  lines.push_back(fmt::format("  {}", help));
  return lines;
}

}  // namespace servers
