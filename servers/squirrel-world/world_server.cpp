// world_server.cpp — SquirrelWorld: sessions, the two clocks, and the end of the game.
#include "world_server.hpp"

#include <algorithm>
#include <cmath>

namespace servers::squirrels {

namespace asio = boost::asio;

namespace {

// A time as the log and the result line write it: the whole ticks elapsed.
long long tick_of(double t) { return static_cast<long long>(std::floor(t)); }

}  // namespace

SquirrelWorld::SquirrelWorld(asio::io_context& io, Game& game, const WorldSettings& settings)
    : io_(io),
      game_(game),
      settings_(settings),
      clock_(settings.speed),
      own_(game.squirrels().size(), 0.0),
      limit_timer_(io) {
  for (size_t i = 0; i < game_.squirrels().size(); ++i)
    expiry_timers_.push_back(std::make_unique<asio::steady_timer>(io));
}

SquirrelWorld::~SquirrelWorld() = default;

int SquirrelWorld::seat_of(const SessionInfo& s) const { return seats_.at(s.number); }

double SquirrelWorld::time_of(int seat) const {
  if (over()) return end_times_[seat];
  return real() ? clock_.now() : own_[seat];
}

double SquirrelWorld::game_time() const {
  if (over()) return end_time_;
  if (real()) return clock_.now();
  double slowest = -1, latest = 0;
  for (size_t i = 0; i < own_.size(); ++i) {
    if (game_.squirrel(static_cast<int>(i)).fate == Fate::Absent) continue;
    latest = std::max(latest, own_[i]);
    if (game_.squirrel(static_cast<int>(i)).fate == Fate::Playing && (slowest < 0 || own_[i] < slowest))
      slowest = own_[i];
  }
  return slowest >= 0 ? slowest : latest;
}

std::vector<double> SquirrelWorld::times() const {
  std::vector<double> t;
  for (size_t i = 0; i < own_.size(); ++i) t.push_back(time_of(static_cast<int>(i)));
  return t;
}

std::optional<std::string> SquirrelWorld::refusal(const SessionInfo&) {
  if (over()) return "the game is over";
  if (game_.joined() >= static_cast<int>(game_.squirrels().size()))
    return "the four squirrels have been given out";
  return std::nullopt;
}

void SquirrelWorld::initialize(const SessionInfo& s) {
  const double now = started_ ? game_time() : 0;
  int seat = *game_.join(now);
  own_[seat] = now;
  seats_[s.number] = seat;
  sessions_[seat] = s.number;
  log->info("client {} plays {}", s.number, game_.squirrel(seat).name);
  if (!started_) {
    if (game_.joined() >= settings_.players) start_clock();
  } else if (real()) {
    arm_expiry(seat);
  }
}

std::vector<std::string> SquirrelWorld::greeting(const SessionInfo& s) {
  return {game_.squirrel(seat_of(s)).name};
}

bool SquirrelWorld::ready(const SessionInfo& s) {
  if (!started_ || over()) return false;
  return real() || own_[seat_of(s)] < game_.rules().time_limit;
}

void SquirrelWorld::start_clock() {
  started_ = true;
  clock_.start();
  game_.start(0);
  std::fill(own_.begin(), own_.end(), 0.0);
  log->notice("the clock starts with {} squirrel{}", game_.joined(), game_.joined() == 1 ? "" : "s");
  if (real()) {
    for (size_t seat = 0; seat < game_.squirrels().size(); ++seat)
      if (game_.squirrel(static_cast<int>(seat)).fate == Fate::Playing) arm_expiry(static_cast<int>(seat));
    limit_timer_.expires_at(clock_.when(game_.rules().time_limit));
    limit_timer_.async_wait([this](boost::system::error_code ec) {
      if (!ec) end_game("time");
    });
  } else {
    last_action_ = GameClock::clock::now();
    watch_idle();
  }
  if (server_) server_->resume_all();
}

void SquirrelWorld::arm_expiry(int seat) {
  asio::steady_timer& t = *expiry_timers_[seat];
  // A microsecond after the expiry time: the squirrel starves when the clock passes it.
  t.expires_at(clock_.when(game_.squirrel(seat).expiry) + std::chrono::microseconds(1));
  t.async_wait([this, seat](boost::system::error_code ec) {
    if (!ec) on_expiry(seat);
  });
}

void SquirrelWorld::on_expiry(int seat) {
  if (over()) return;
  const double now = clock_.now();
  if (game_.starve_if_due(seat, now)) {
    log->info("{} starved at time {}", game_.squirrel(seat).name, tick_of(now));
    close_seat(seat, "its squirrel starved");
    maybe_end();
  } else if (game_.squirrel(seat).fate == Fate::Playing) {
    arm_expiry(seat);   // woken early
  }
}

void SquirrelWorld::watch_idle() {
  limit_timer_.expires_after(std::chrono::milliseconds(250));
  limit_timer_.async_wait([this](boost::system::error_code ec) {
    if (ec || over()) return;
    if (GameClock::clock::now() - last_action_ >= settings_.idle) {
      log->info("no squirrel has acted for {} ms", settings_.idle.count());
      end_game("idle");
      return;
    }
    watch_idle();
  });
}

void SquirrelWorld::close_seat(int seat, const std::string& how) {
  auto it = sessions_.find(seat);
  if (it != sessions_.end() && server_) server_->close_session(it->second, how);
}

// The squirrel has starved (its game is over): its connection closes without an answer.
void SquirrelWorld::starved(int seat, Response& r) {
  log->info("{} starved at time {}", game_.squirrel(seat).name, tick_of(game_.squirrel(seat).left_at));
  r.replies.clear();
  r.delay = std::chrono::nanoseconds(0);
  r.close_after = "its squirrel starved";
}

Response SquirrelWorld::service(const Action& a, const SessionInfo& s) {
  const int seat = seat_of(s);
  const double now = time_of(seat);
  Response r;
  const Squirrel& q = game_.squirrel(seat);
  if (game_.starve_if_due(seat, now)) {
    starved(seat, r);
    return r;
  }
  if (q.fate != Fate::Playing || over()) return r;
  last_action_ = GameClock::clock::now();
  // Only a bare symbol can be a known action; anything else is answered with the list.
  const std::string_view name = a.args.empty() ? std::string_view(a.name) : std::string_view("?");
  const Cell was = q.cell;
  Outcome o = game_.act(seat, name, now);
  if (settings_.trace)
    log->info("{} {}: {} -> {}", tick_of(now), q.name, abbreviate(a.text()), o.answer);
  if (name == "pick" && o.answer == "ok")
    log->info("{} picks an acorn at ({} {}) at time {}", q.name, q.cell.x, q.cell.y, tick_of(now));
  else if (name == "eat" && o.answer == "ok")
    log->info("{} eats an acorn at time {}", q.name, tick_of(now));
  else if (name == "build" && o.answer == "ok")
    log->info("{} builds a wall {} of ({} {}) at time {}", q.name, heading_name(q.heading), q.cell.x,
              q.cell.y, tick_of(now));
  else if (name == "forward" && o.answer == "fail")
    log->info("{} walks into a wall {} of ({} {}) at time {}", q.name, heading_name(q.heading), was.x,
              was.y, tick_of(now));
  if (q.fate == Fate::Starved) {   // the bump took its last energy
    starved(seat, r);
    return r;
  }
  const double answered = now + o.duration;
  if (real()) {
    if (o.expiry_changed) arm_expiry(seat);
    r.delay = clock_.real(o.duration);
  } else {
    own_[seat] = answered + settings_.pace;
    if (q.fate == Fate::Playing && answered > q.expiry) {   // it starves before the answer
      game_.leave(seat, Fate::Starved, q.expiry);
      own_[seat] = q.expiry;
      starved(seat, r);
      return r;
    }
    if (answered > game_.rules().time_limit) {   // the answer would come after the end
      own_[seat] = game_.rules().time_limit;
      r.after = [this] { maybe_end(); };
      return r;
    }
    r.after = [this] { maybe_end(); };
  }
  r.replies.push_back(std::move(o.answer));
  if (q.fate == Fate::Quit) {
    log->info("{} quits at time {}", q.name, tick_of(now));
    r.close_after = "its squirrel quit";
  }
  if (o.won) {
    log->notice("{} wins at time {}: {} acorns at ({} {})", q.name, tick_of(now),
                game_.world().acorns(q.cell), q.cell.x, q.cell.y);
    r.after = [this] {
      win_answered_ = true;
      maybe_end();
    };
  }
  return r;
}

Response SquirrelWorld::malformed(std::string_view why, const SessionInfo& s) {
  const int seat = seat_of(s);
  log->warn("client {} ({}) sent garbage and loses {}: {}", s.number, s.peer,
            game_.squirrel(seat).name, why);
  if (!over()) game_.leave(seat, Fate::Expelled, time_of(seat));
  Response r;
  r.close_after = "it sent garbage";
  return r;
}

void SquirrelWorld::finalize(const SessionInfo& s, std::string_view) {
  const int seat = seat_of(s);
  sessions_.erase(seat);
  expiry_timers_[seat]->cancel();
  if (over()) return;   // the squirrels still playing at the end stay so in the result
  if (game_.squirrel(seat).fate == Fate::Playing) {
    game_.leave(seat, Fate::Disconnected, time_of(seat));
    log->info("{} is out of the game: its client went away", game_.squirrel(seat).name);
  }
  if (game_.winner() == seat) win_answered_ = true;
  maybe_end();
}

void SquirrelWorld::maybe_end() {
  if (over()) return;
  if (game_.winner()) {
    if (win_answered_) end_game("won");
    return;
  }
  if (started_ && !game_.anyone_playing()) {
    end_game("empty");
    return;
  }
  if (!real() && started_) {   // everyone in play has reached the time limit
    bool all_done = true;
    for (size_t i = 0; i < own_.size(); ++i)
      if (game_.squirrel(static_cast<int>(i)).fate == Fate::Playing &&
          own_[i] < game_.rules().time_limit)
        all_done = false;
    if (all_done) end_game("time");
  }
}

void SquirrelWorld::end_game(const std::string& why) {
  if (over()) return;
  const double limit = game_.rules().time_limit;
  double at = real() ? std::min(clock_.now(), limit) : 0;
  std::vector<double> each(own_.size(), at);
  if (!real()) {
    for (size_t i = 0; i < own_.size(); ++i) {
      const Squirrel& q = game_.squirrel(static_cast<int>(i));
      each[i] = q.fate == Fate::Playing || q.fate == Fate::Won ? std::min(own_[i], limit) : q.left_at;
      if (q.fate != Fate::Absent) at = std::max(at, each[i]);
    }
    if (why == "time") at = limit;
  }
  end_times_ = each;
  end_time_ = at;
  end_ = why;
  limit_timer_.cancel();
  for (auto& t : expiry_timers_) t->cancel();
  std::string result = result_line(game_, settings_.seed, end_time_, why, end_times_);
  log->notice("the game is over ({}) at time {}", why, tick_of(end_time_));
  if (server_) server_->shutdown("the game is over");
  if (on_over) on_over(result);
}

void SquirrelWorld::stop(const std::string& why) { end_game(why); }

Snapshot SquirrelWorld::snapshot() const {
  int waiting = started_ ? 0 : std::max(0, settings_.players - game_.joined());
  return take_snapshot(game_, game_time(), times(), real() ? settings_.speed : 0, settings_.seed,
                       waiting, end_);
}

}  // namespace servers::squirrels
