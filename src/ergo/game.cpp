// game.cpp — minimax with alpha-beta pruning over an explicit stack, undoing moves with the trail.
#include "ergo/game.hpp"

#include <vector>

#include "ergo/bat.hpp"
#include "print/printer.hpp"
#include "data/numbers.hpp"

namespace ergo {

// The search computes, from the current position,
//
//   value(max?, d, alpha, beta):
//     w := (winner); when w is true the value is (* w infinity);
//     otherwise when (= d 0) the value is (static);
//     otherwise the legal moves m1 ... mk (all judged by legal-action? in
//     this position before any is tried, in the order of acts) are tried in
//     turn, with a := alpha, b := beta, best := #f:
//       v := value(not max?, d - 1, a, b) in the position after mi
//       max?:  v >= b: stop, the value is b;   v > a: a := v, best := mi
//       min?:  v <= a: stop, the value is a;   v < b: b := v, best := mi
//     and when no move is left the value is a (max?) or b (min?).
//
// The root starts with alpha = -(infinity + 1) and beta = infinity + 1 and
// answers its best (so #f for a position that is over, at depth 0, without a
// legal move, or cut off before any move improved on its bound). Ties keep
// the earlier move. Values are Scheme reals compared as Racket's >=, >, <=, <
// do (NaN compares false), with a fast path for fixnums.
//
// Instead of recursion, each position being expanded is a Frame on frames_;
// its legal moves are a slice of moves_. A move is made with change-state
// while the trail is on, and undone with undo_to(the frame's mark) when its
// value comes back, so no state is copied per node. Scheme code (winner,
// static, prerequisites, effects) runs through Interp::apply and returns
// before the loop goes on; nothing is recursive in C++.

namespace {

class Search : public RootScanner {
 public:
  Search(Interp& interp, const GameSpec& spec, GameSearchStats& stats)
      : I(interp), E(ergo_state(interp)), spec_(spec), stats_(stats) {
    I.heap.add_root_scanner(this);
  }
  ~Search() override { I.heap.remove_root_scanner(this); }
  Search(const Search&) = delete;
  Search& operator=(const Search&) = delete;

  Value run(bool max);

  void scan_roots(Heap& heap) override {
    heap.mark_range(acts_.data(), acts_.data() + acts_.size());
    heap.mark_range(moves_.data(), moves_.data() + moves_.size());
    for (const Frame& f : frames_) {
      heap.mark_value(f.depth);
      heap.mark_value(f.alpha);
      heap.mark_value(f.beta);
      heap.mark_value(f.best);
      heap.mark_value(f.cur);
    }
  }

 private:
  // A position whose moves are being tried.
  struct Frame {
    Value depth;   // remaining depth d of this position
    Value alpha;   // a
    Value beta;    // b
    Value best;    // the move that set the current bound, or #f
    Value cur;     // the move whose value is being computed
    size_t first;  // moves_[first, end) are the legal moves here
    size_t next;   // the next move to try
    size_t end;
    size_t mark;   // trail mark of this position
    bool max;
  };

  void collect_actions();
  // Visit the current position: true, with its value in *out, when it is a
  // leaf (over, or depth exhausted); otherwise a frame is pushed.
  bool enter(bool max, Value depth, Value alpha, Value beta, Value* out);
  // The value v of f's current move is known: undo the move and update f.
  // False on a cutoff, with the frame's value in *out.
  bool take_value(Frame& f, Value v, Value* out);

  int compare(Value a, Value b, const char* who);
  bool depth_is_zero(Value d);
  Value decrement(Value d);

  Interp& I;
  ErgoState& E;
  const GameSpec& spec_;
  GameSearchStats& stats_;
  std::vector<Value> acts_;  // the candidate moves, in order
  std::vector<Value> moves_;
  std::vector<Frame> frames_;
};

void Search::collect_actions() { collect_game_actions(I, spec_.acts, acts_); }

int Search::compare(Value a, Value b, const char* who) {
  if (a.is_fixnum() && b.is_fixnum()) {
    int64_t x = a.as_fixnum(), y = b.as_fixnum();
    return x < y ? -1 : (x > y ? 1 : 0);
  }
  if (!num::is_real(a)) throw_wrong_type(I, who, "real?", a);
  if (!num::is_real(b)) throw_wrong_type(I, who, "real?", b);
  return num::compare(I, a, b, who);
}

bool Search::depth_is_zero(Value d) {
  if (d.is_fixnum()) return d.as_fixnum() == 0;
  if (!num::is_number(d)) throw_wrong_type(I, "=", "number?", d);
  return num::is_zero(I, d, "=");
}

Value Search::decrement(Value d) {
  if (d.is_fixnum() && d.as_fixnum() > Value::kFixMin) return Value::fixnum(d.as_fixnum() - 1);
  return num::sub(I, d, Value::fixnum(1));
}

bool Search::enter(bool max, Value depth, Value alpha, Value beta, Value* out) {
  ++stats_.nodes;
  Value w = I.call0(spec_.winner);
  if (w.is_true()) {
    *out = num::mul(I, w, spec_.infinity);
    return true;
  }
  if (depth_is_zero(depth)) {
    ++stats_.leaves;
    *out = spec_.statics.is_unsupplied() ? Value::fixnum(0) : I.call0(spec_.statics);
    return true;
  }
  size_t first = moves_.size();
  for (size_t i = 0; i < acts_.size(); ++i) {
    Value a = acts_[i];
    if (E.legal(a).is_true()) moves_.push_back(a);
  }
  frames_.push_back(Frame{depth, alpha, beta, kFalse, kFalse, first, first, moves_.size(), E.trail_mark(), max});
  return false;
}

bool Search::take_value(Frame& f, Value v, Value* out) {
  E.undo_to(f.mark);
  if (f.max) {
    int c = compare(v, f.beta, ">=");
    if (c == 0 || c == 1) {
      ++stats_.cutoffs;
      *out = f.beta;
      return false;
    }
    c = compare(v, f.alpha, ">");
    if (c == 1) {
      f.alpha = v;
      f.best = f.cur;
    }
  } else {
    int c = compare(v, f.alpha, "<=");
    if (c == 0 || c == -1) {
      ++stats_.cutoffs;
      *out = f.alpha;
      return false;
    }
    c = compare(v, f.beta, "<");
    if (c == -1) {
      f.beta = v;
      f.best = f.cur;
    }
  }
  return true;
}

Value Search::run(bool max) {
  Value beta = num::add(I, spec_.infinity, Value::fixnum(1));
  Value alpha = num::negate(I, beta);
  collect_actions();

  struct Restore {
    ErgoState& E;
    size_t base;
    bool on;
    ~Restore() {
      E.undo_to(base);
      E.trail_on = on;
    }
  } restore{E, E.trail_mark(), E.trail_on};
  E.trail_on = true;

  Value v;
  if (enter(max, spec_.depth, alpha, beta, &v)) return kFalse;
  for (;;) {
    Frame* f = &frames_.back();
    if (f->next < f->end) {
      Value move = moves_[f->next++];
      f->cur = move;
      E.change_state(move);
      Value d = decrement(f->depth);
      if (!enter(!f->max, d, f->alpha, f->beta, &v)) continue;  // a new frame is on top
      f = &frames_.back();
      if (take_value(*f, v, &v)) continue;
    } else {
      v = f->max ? f->alpha : f->beta;
    }
    // f is finished with value v: hand it to the frames below.
    for (;;) {
      Value best = f->best;
      moves_.resize(f->first);
      frames_.pop_back();
      if (frames_.empty()) return best;
      f = &frames_.back();
      if (take_value(*f, v, &v)) break;
    }
  }
}

}  // namespace

void collect_game_actions(Interp& I, Value acts, std::vector<Value>& out) {
  if (acts.is_null() || is_pair(acts)) {
    Value l = acts;
    for (; is_pair(l); l = cdr(l)) out.push_back(car(l));
    if (l.is_null()) return;
  } else if (is_vector(acts)) {
    out.insert(out.end(), vector_data(acts), vector_data(acts) + vector_length(acts));
    return;
  } else if (acts.is_fixnum() && acts.as_fixnum() >= 0) {
    for (int64_t i = 0; i < acts.as_fixnum(); ++i) out.push_back(Value::fixnum(i));
    return;
  }
  throw_exn(I, ExnKind::Contract,
            "for: expected a sequence for a, got something else: " + print_to_string(I, acts, PrintStyle::Print));
}

Value best_game_move(Interp& I, const GameSpec& spec, bool max, GameSearchStats* stats) {
  GameSearchStats local;
  Search search(I, spec, stats ? *stats : local);
  return search.run(max);
}

}  // namespace ergo
