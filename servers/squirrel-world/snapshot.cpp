// snapshot.cpp — take_snapshot and snapshot_json.
#include "snapshot.hpp"

#include <cmath>

#include <fmt/format.h>

namespace servers::squirrels {

Snapshot take_snapshot(const Game& g, double time, const std::vector<double>& times, double speed,
                       std::uint64_t seed, int waiting, const std::string& end) {
  Snapshot s;
  s.columns = g.world().columns();
  s.rows = g.world().rows();
  s.time = static_cast<long>(std::floor(time));
  s.time_limit = static_cast<long>(g.rules().time_limit);
  s.speed = speed;
  s.seed = seed;
  s.started = g.started();
  s.waiting = waiting;
  s.end = end;
  if (g.winner()) s.winner = g.squirrel(*g.winner()).name;
  s.walls = g.world().wall_units();
  s.acorns = g.world().acorn_cells();
  for (int i = 0; i < static_cast<int>(g.squirrels().size()); ++i) {
    const Squirrel& q = g.squirrel(i);
    const double now = times[i];
    SquirrelView v;
    v.name = q.name;
    v.cell = q.cell;
    v.heading = q.heading;
    v.carrying = q.carrying;
    v.eaten = q.eaten;
    v.energy = static_cast<long>(std::floor(g.energy(i, now)));
    v.percent = g.feel(i, now);
    v.actions = q.actions;
    v.fate = q.fate;
    if (q.fate == Fate::Playing && now < q.busy_until) v.doing = q.doing;
    s.squirrels.push_back(std::move(v));
  }
  return s;
}

std::string clock_text(const Snapshot& s) {
  return s.speed > 0 ? fmt::format("speed {}", s.speed) : std::string("actions clock");
}

std::string snapshot_json(const Snapshot& s) {
  std::string out = fmt::format(
      "{{\"columns\":{},\"rows\":{},\"time\":{},\"limit\":{},\"speed\":{},\"clock\":\"{}\","
      "\"seed\":\"{}\",\"started\":{},\"waiting\":{},\"end\":\"{}\",\"winner\":{},\"walls\":[",
      s.columns, s.rows, s.time, s.time_limit, s.speed, clock_text(s), s.seed, s.started ? "true" : "false",
      s.waiting, s.end, s.winner ? "\"" + *s.winner + "\"" : "null");
  for (size_t i = 0; i < s.walls.size(); ++i) {
    const WallSegment& w = s.walls[i];
    out += fmt::format("{}[{},{},{},{}]", i ? "," : "", w.x0, w.y0, w.x1, w.y1);
  }
  out += "],\"acorns\":[";
  for (size_t i = 0; i < s.acorns.size(); ++i)
    out += fmt::format("{}[{},{},{}]", i ? "," : "", s.acorns[i].first.x, s.acorns[i].first.y,
                       s.acorns[i].second);
  out += "],\"squirrels\":[";
  for (size_t i = 0; i < s.squirrels.size(); ++i) {
    const SquirrelView& q = s.squirrels[i];
    // Names, fates and actions are the server's own words: no escaping needed.
    out += fmt::format(
        "{}{{\"name\":\"{}\",\"x\":{},\"y\":{},\"heading\":\"{}\",\"carrying\":{},\"eaten\":{},"
        "\"energy\":{},\"percent\":{},\"actions\":{},\"fate\":\"{}\",\"doing\":\"{}\"}}",
        i ? "," : "", q.name, q.cell.x, q.cell.y, heading_name(q.heading), q.carrying, q.eaten,
        q.energy, q.percent, q.actions, fate_name(q.fate), q.doing);
  }
  return out + "]}";
}

}  // namespace servers::squirrels
