// game.cpp — Game: the actions of the squirrels and what they do to the world.
#include "game.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace servers::squirrels {

const char* fate_name(Fate f) {
  switch (f) {
    case Fate::Absent: return "absent";
    case Fate::Playing: return "playing";
    case Fate::Won: return "won";
    case Fate::Starved: return "starved";
    case Fate::Quit: return "quit";
    case Fate::Disconnected: return "disconnected";
    case Fate::Expelled: return "expelled";
  }
  return "?";
}

std::array<Start, 4> starts(const World& w) {
  const int right = w.columns() - 1, bottom = w.rows() - 1;
  return {{{"Nutty", {0, bottom}, Heading::North},
           {"Skwirl", {right, 0}, Heading::South},
           {"Edgy", {0, 0}, Heading::East},
           {"Wally", {right, bottom}, Heading::West}}};
}

namespace {

struct ActionInfo {
  const char* name;
  int duration;
};

// The protocol's actions and their durations, in ticks.
constexpr ActionInfo kActions[] = {
    {"left", 1},  {"right", 1}, {"forward", 1}, {"pick", 30},  {"drop", 30},   {"eat", 60},
    {"build", 40}, {"feel", 1},  {"look", 10},   {"smell", 4}, {"listen", 40}, {"quit", 1},
};

}  // namespace

const std::vector<std::string>& Game::action_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const ActionInfo& a : kActions) v.push_back(a.name);
    return v;
  }();
  return names;
}

int Game::duration(std::string_view action) {
  for (const ActionInfo& a : kActions)
    if (action == a.name) return a.duration;
  return 1;
}

Game::Game(World world, Rules rules) : world_(std::move(world)), rules_(rules) {
  for (const Start& s : starts(world_)) {
    Squirrel q;
    q.name = s.name;
    q.cell = s.cell;
    q.heading = s.heading;
    squirrels_.push_back(q);
  }
}

std::optional<int> Game::join(double now) {
  if (joined_ >= static_cast<int>(squirrels_.size())) return std::nullopt;
  int seat = joined_++;
  Squirrel& s = squirrels_[seat];
  s.fate = Fate::Playing;
  s.expiry = (started_ ? now : 0) + rules_.energy;
  return seat;
}

void Game::start(double now) {
  started_ = true;
  for (Squirrel& s : squirrels_)
    if (s.fate == Fate::Playing) s.expiry = now + rules_.energy;
}

Outcome Game::act(int seat, std::string_view action, double now) {
  Squirrel& s = squirrels_[seat];
  Outcome o;
  o.duration = duration(action);
  ++s.actions;
  s.busy_until = now + o.duration;
  s.doing = std::string(action);
  auto ok = [&](bool done) { o.answer = done ? "ok" : "fail"; };

  if (action == "left") {
    s.heading = left_of(s.heading);
    ok(true);
  } else if (action == "right") {
    s.heading = right_of(s.heading);
    ok(true);
  } else if (action == "forward") {
    if (world_.blocked(s.cell, s.heading)) {
      s.expiry -= rules_.bump;
      o.expiry_changed = true;
      ok(false);
      if (now > s.expiry) {
        leave(seat, Fate::Starved, now);
        o.left = true;
      }
    } else {
      s.cell = ahead(s.cell, s.heading);
      ok(true);
    }
  } else if (action == "pick") {
    bool alone = std::none_of(squirrels_.begin(), squirrels_.end(), [&](const Squirrel& q) {
      return &q != &s && q.fate == Fate::Playing && q.cell == s.cell;
    });
    bool done = alone && s.carrying < rules_.max_carry && world_.take_acorn(s.cell);
    if (done) ++s.carrying;
    ok(done);
  } else if (action == "drop") {
    bool done = s.carrying > 0;
    if (done) {
      --s.carrying;
      world_.add_acorns(s.cell, 1);
      if (!winner_ && world_.acorns(s.cell) >= rules_.winning_pile) {
        winner_ = seat;
        s.fate = Fate::Won;
        s.left_at = now;
        o.won = true;
      }
    }
    ok(done);
  } else if (action == "eat") {
    bool done = s.carrying > 0;
    if (done) {
      --s.carrying;
      ++s.eaten;
      s.expiry = std::min(s.expiry + rules_.meal, now + rules_.energy);
      o.expiry_changed = true;
    }
    ok(done);
  } else if (action == "build") {
    ok(world_.build(s.cell, s.heading));
  } else if (action == "feel") {
    o.answer = std::to_string(feel(seat, now));
  } else if (action == "look") {
    o.answer = world_.blocked(s.cell, s.heading) ? "wall" : "nothing";
  } else if (action == "smell") {
    o.answer = smell(seat);
  } else if (action == "listen") {
    o.answer = listen(seat);
  } else if (action == "quit") {
    ok(true);
    leave(seat, Fate::Quit, now);
    o.left = true;
  } else {
    s.doing = "?";
    std::string list = "(";
    for (const std::string& n : action_names()) {
      if (list.size() > 1) list += ' ';
      list += n;
    }
    o.answer = list + ")";
  }
  return o;
}

void Game::leave(int seat, Fate how, double now) {
  Squirrel& s = squirrels_[seat];
  if (s.fate != Fate::Playing) return;
  s.fate = how;
  s.left_at = now;
  s.doing.clear();
  world_.add_acorns(s.cell, s.carrying);
  s.carrying = 0;
}

bool Game::starve_if_due(int seat, double now) {
  Squirrel& s = squirrels_[seat];
  if (s.fate != Fate::Playing || !started_ || now <= s.expiry) return false;
  leave(seat, Fate::Starved, std::min(now, std::max(s.expiry, 0.0)));
  return true;
}

double Game::energy(int seat, double now) const {
  const Squirrel& s = squirrels_[seat];
  if (s.fate != Fate::Playing && s.fate != Fate::Won) return 0;
  if (!started_) return rules_.energy;
  return std::max(0.0, s.expiry - now);
}

int Game::feel(int seat, double now) const {
  long percent = std::lround(100 * energy(seat, now) / rules_.energy);
  return static_cast<int>(std::clamp(percent, 0L, 100L));
}

bool Game::anyone_playing() const {
  return std::any_of(squirrels_.begin(), squirrels_.end(),
                     [](const Squirrel& s) { return s.fate == Fate::Playing; });
}

bool Game::over(double now) const {
  return winner_.has_value() || now >= rules_.time_limit || (started_ && !anyone_playing());
}

std::string Game::smell(int seat) const {
  const Squirrel& s = squirrels_[seat];
  int others = 0;
  for (const Squirrel& q : squirrels_)
    if (&q != &s && q.fate == Fate::Playing && q.cell == s.cell) ++others;
  return fmt::format("({} {})", world_.acorns(s.cell), others);
}

std::string Game::listen(int seat) const {
  const Squirrel& s = squirrels_[seat];
  std::string out = "(";
  for (const Squirrel& q : squirrels_) {
    if (&q == &s || q.fate != Fate::Playing) continue;
    int dx = q.cell.x - s.cell.x, dy = q.cell.y - s.cell.y;
    if (std::abs(dx) > rules_.hearing || std::abs(dy) > rules_.hearing) continue;
    if (!world_.clear_line(s.cell, q.cell)) continue;
    // (to the listener's right, ahead of it)
    int i = 0, j = 0;
    switch (s.heading) {
      case Heading::North: i = dx, j = -dy; break;
      case Heading::South: i = -dx, j = dy; break;
      case Heading::East: i = dy, j = dx; break;
      case Heading::West: i = -dy, j = -dx; break;
    }
    if (out.size() > 1) out += ' ';
    out += fmt::format("({} {})", i, j);
  }
  return out + ")";
}

std::string result_line(const Game& g, std::uint64_t seed, double time, std::string_view end) {
  return result_line(g, seed, time, end, std::vector<double>(g.squirrels().size(), time));
}

std::string result_line(const Game& g, std::uint64_t seed, double time, std::string_view end,
                        const std::vector<double>& times) {
  std::string line = fmt::format("(squirrel-world (seed {}) (time {}) (end {}) (winner {}) (squirrels",
                                 seed, static_cast<long long>(std::floor(time)), end,
                                 g.winner() ? g.squirrel(*g.winner()).name : "#f");
  for (int i = 0; i < static_cast<int>(g.squirrels().size()); ++i) {
    const Squirrel& s = g.squirrel(i);
    line += fmt::format(" ({} {} (acorns {}) (eaten {}) (energy {}) (actions {}))", s.name,
                        fate_name(s.fate), s.carrying, s.eaten,
                        static_cast<long long>(std::floor(g.energy(i, times[i]))), s.actions);
  }
  return line + "))";
}

}  // namespace servers::squirrels
