// genplan.cpp — ergo-genplan: FSA plans over belief states, by depth-first search with iterative deepening.
#include <string>

#include "ergo/bat.hpp"
#include "ergo/fsa.hpp"
#include "ergo/planners.hpp"
#include "ergo/progress_line.hpp"
#include "ergo/worlds.hpp"
#include "runtime/keyword_args.hpp"
#include "data/port.hpp"

namespace ergo {

// The search (the book's Section 12.4.2). A node is a plan state q reached
// with belief state b and a number of steps d left:
//
//   * at q = 0, or when no world is possible, the goal must be known in b;
//   * otherwise the node fails when prune holds, when d = 0, or when it
//     repeats the history of its path (the pair (q, b); with #:loop? the
//     belief b alone, except the most recent one);
//   * else q's action, if the plan has one, or each action in turn, must be
//     known to be legal; its outcomes (the groups of the partition of b by
//     sensing result, ordered by #:loose?) are then solved one after the
//     other: for outcome r, the plan's transition from q on r if there is
//     one, else each plan state q' in 0..n (n the largest state so far, and
//     n+1 while the plan is smaller than the limit), adding (q q' a r).
//
// All the outcomes of a node must be solved, each in the plan left by the
// previous one; a failure backtracks to the latest alternative. This is the
// book's continuation-passing search run as a machine: success continuations
// are frames (the remaining outcomes of a node), failure continuations are
// choice points on a stack. Frames and history nodes live in arenas that a
// choice point truncates back to their size at its creation; the plan is a
// PlanTrail, truncated the same way. No recursion, no Scheme allocation.
namespace {

class GenPlanner {
 public:
  struct Options {
    int64_t states = 10;
    bool deep = true;
    int64_t steps = 30;
    Value prune = kFalse;  // a thunk or #f
    bool loop = false;
    Value draw = kTrue;  // #:draw?: #f, #t or a picture format
    bool loose = true;
  };

  GenPlanner(Interp& I, PlannerScope& scope, BeliefSets& sets, Value goal, Value acts, const Options& o,
             WorldTable& wt, int32_t start)
      : I(I), scope_(scope), sets_(sets), goal_(goal), acts_(acts), o_(o), wt_(wt), start_(start) {}

  // Search for a plan of at most max_states states; the plan is in plan_.
  bool search(int32_t max_states);

  uint64_t candidates = 0;
  PlanTrail plan_;
  ProgressLine* progress = nullptr;  // counts the actions tried

 private:
  struct Frame {  // the outcomes of a node still to solve
    int32_t parent, groups, idx, q, act, d, h;
  };
  // The history of a path: a linked list of nodes, each with a 256-bit
  // Bloom filter of the entries from it to the root, so that most checks
  // for a repeated entry need no walk.
  struct HNode {
    int32_t q, b, parent;
    uint64_t bloom[4];
  };
  uint32_t history_key(int32_t q, int32_t b) const {
    uint32_t x = o_.loop ? uint32_t(b) : uint32_t(b) * 64u + uint32_t(q);
    return (x * 2654435761u) >> 24;  // 0..255
  }
  void push_history(int32_t q, int32_t b, int32_t h) {
    HNode node{q, b, h, {0, 0, 0, 0}};
    if (h >= 0)
      for (int i = 0; i < 4; ++i) node.bloom[i] = hnodes_[size_t(h)].bloom[i];
    uint32_t key = history_key(q, b);
    node.bloom[key >> 6] |= uint64_t(1) << (key & 63);
    hnodes_.push_back(node);
  }
  enum class CpKind : uint8_t { Action, Target };
  struct ChoicePoint {
    CpKind kind;
    int32_t plan_len, frames, hnodes, acts;  // sizes to truncate back to
    int32_t n, q, b, d, h, k;
    int32_t next, last;  // Action: positions in acts_arena_; Target: plan states
    int32_t act, r;      // Target
  };

  bool visited(int32_t q, int32_t b, int32_t h) const;
  bool pruned();
  // The actions to try at a node with belief b: a slice of acts_arena_.
  void node_actions(int32_t b, int32_t* from, int32_t* to);
  void push_cp(CpKind kind, int32_t n, int32_t q, int32_t b, int32_t d, int32_t h, int32_t k, int32_t next,
               int32_t last, int32_t act = 0, int32_t r = 0) {
    cps_.push_back(ChoicePoint{kind, int32_t(plan_.size()), int32_t(frames_.size()), int32_t(hnodes_.size()),
                               int32_t(acts_arena_.size()), n, q, b, d, h, k, next, last, act, r});
  }

  Interp& I;
  PlannerScope& scope_;
  BeliefSets& sets_;
  Value goal_, acts_;
  const Options& o_;
  WorldTable& wt_;
  int32_t start_;
  int32_t max_states_ = 1;

  std::vector<Frame> frames_;
  std::vector<HNode> hnodes_;
  std::vector<ChoicePoint> cps_;
  std::vector<int32_t> acts_arena_;
  std::vector<int32_t> list_acts_;  // the actions, when given as a list
  bool acts_listed_ = false;
};

bool GenPlanner::visited(int32_t q, int32_t b, int32_t h) const {
  // with #:loop?, the belief state anywhere in the history but its latest
  // entry; else the pair (q, b) anywhere in it
  int32_t from = o_.loop && h >= 0 ? hnodes_[size_t(h)].parent : h;
  if (from < 0) return false;
  uint32_t key = history_key(q, b);
  if (!(hnodes_[size_t(from)].bloom[key >> 6] & (uint64_t(1) << (key & 63)))) return false;
  if (o_.loop) {
    for (int32_t i = from; i >= 0; i = hnodes_[size_t(i)].parent)
      if (hnodes_[size_t(i)].b == b) return true;
    return false;
  }
  for (int32_t i = from; i >= 0; i = hnodes_[size_t(i)].parent)
    if (hnodes_[size_t(i)].b == b && hnodes_[size_t(i)].q == q) return true;
  return false;
}

bool GenPlanner::pruned() {
  if (o_.prune.is_false()) return false;
  // prune runs in the state the planner was called in
  scope_.restore_fluents();
  wt_.forget_loaded();
  return I.call0(o_.prune).is_true();
}

void GenPlanner::node_actions(int32_t b, int32_t* from, int32_t* to) {
  if (is_pair(acts_) || acts_.is_null()) {
    if (!acts_listed_) {
      for (Value l = acts_; is_pair(l); l = cdr(l)) list_acts_.push_back(wt_.intern_action(car(l)));
      acts_listed_ = true;
    }
    *from = int32_t(acts_arena_.size());
    acts_arena_.insert(acts_arena_.end(), list_acts_.begin(), list_acts_.end());
    *to = int32_t(acts_arena_.size());
    return;
  }
  // a procedure: called with the worlds of b as the possible states
  Value l = sets_.call_with(b, acts_);
  wt_.forget_loaded();
  Value t = l;
  while (is_pair(t)) t = cdr(t);
  if (!t.is_null()) throw_wrong_type(I, "ergo-genplan", "list?", l);
  *from = int32_t(acts_arena_.size());
  for (; is_pair(l); l = cdr(l)) acts_arena_.push_back(wt_.intern_action(car(l)));
  *to = int32_t(acts_arena_.size());
}

bool GenPlanner::search(int32_t max_states) {
  max_states_ = max_states;
  plan_.truncate(0);
  frames_.clear();
  hnodes_.clear();
  cps_.clear();
  acts_arena_.clear();

  enum class Op { Plan, DoAct, Outcomes, Succ, Fail };
  // registers
  int32_t q = 1, b = start_, n = 1, d = int32_t(std::min<int64_t>(o_.steps, INT32_MAX)), h = -1, k = -1;
  int32_t act = 0, groups = 0, idx = 0;
  Op op = Op::Plan;
  for (;;) {
    switch (op) {
      case Op::Plan: {
        if (q == 0 || wt_.belief_size(b) == 0) {
          op = wt_.goal_known(b, goal_) ? Op::Succ : Op::Fail;
          break;
        }
        if (pruned() || d == 0 || visited(q, b, h)) {
          op = Op::Fail;
          break;
        }
        int32_t fixed = plan_.act_of(q);
        if (fixed >= 0) {
          act = fixed;
          op = Op::DoAct;
          break;
        }
        int32_t from, to;
        node_actions(b, &from, &to);
        if (from == to) {
          op = Op::Fail;
          break;
        }
        if (from + 1 < to) push_cp(CpKind::Action, n, q, b, d, h, k, from + 1, to);
        act = acts_arena_[size_t(from)];
        op = Op::DoAct;
        break;
      }
      case Op::DoAct: {
        // registers q b n d h k, and the action act
        if (!wt_.legal(b, act)) {
          op = Op::Fail;
          break;
        }
        progress->step(size_t(o_.steps - d));
        groups = wt_.partition(b, act);
        idx = 0;
        push_history(q, b, h);
        h = int32_t(hnodes_.size()) - 1;
        d -= 1;
        op = Op::Outcomes;
        break;
      }
      case Op::Outcomes: {
        // registers q act groups idx n d h k
        if (idx == wt_.group_count(groups)) {
          op = Op::Succ;
          break;
        }
        WorldTable::Group g = wt_.group(groups, idx);
        ++candidates;
        frames_.push_back(Frame{k, groups, idx + 1, q, act, d, h});
        int32_t kstar = int32_t(frames_.size()) - 1;
        int32_t target = plan_.next_of(q, g.r);
        if (target < 0) {
          int32_t last = n < max_states_ ? n + 1 : n;
          if (last > 0) push_cp(CpKind::Target, n, q, g.b, d, h, kstar, 1, last, act, g.r);
          plan_.add(q, 0, act, g.r);
          target = 0;
        }
        q = target;
        b = g.b;
        k = kstar;
        op = Op::Plan;
        break;
      }
      case Op::Succ: {
        if (k < 0) return true;
        const Frame& f = frames_[size_t(k)];
        groups = f.groups;
        idx = f.idx;
        q = f.q;
        act = f.act;
        d = f.d;
        h = f.h;
        k = f.parent;
        op = Op::Outcomes;
        break;
      }
      case Op::Fail: {
        if (cps_.empty()) return false;
        ChoicePoint& cp = cps_.back();
        plan_.truncate(size_t(cp.plan_len));
        frames_.resize(size_t(cp.frames));
        hnodes_.resize(size_t(cp.hnodes));
        acts_arena_.resize(size_t(cp.acts));
        int32_t pos = cp.next++;
        n = cp.n;
        q = cp.q;
        b = cp.b;
        d = cp.d;
        h = cp.h;
        k = cp.k;
        if (cp.kind == CpKind::Action) {
          act = acts_arena_[size_t(pos)];
          if (cp.next == cp.last) cps_.pop_back();
          op = Op::DoAct;
        } else {
          int32_t a = cp.act, r = cp.r;
          if (pos == cp.last) cps_.pop_back();
          plan_.add(q, pos, a, r);
          n = std::max(n, pos);
          q = pos;
          op = Op::Plan;
        }
        break;
      }
    }
  }
}

}  // namespace

// (ergo-genplan goal actions #:states #:deep? #:steps #:prune #:loop? #:draw? #:loose?)
Value p_ergo_genplan(Interp& I, Value* a, int argc) {
  FluentsShownScope shown(ergo_state(I));
  KeywordArgs kw(I, "ergo-genplan", a, argc, {"states", "deep?", "steps", "prune", "loop?", "draw?", "loose?"});
  if (kw.positional() != 2) throw_arity(I, a[-1], a, argc);
  Value goal = a[0], acts = a[1];
  GenPlanner::Options o;
  auto count = [&](const char* key, int64_t dflt, int64_t least) {
    Value v = kw.get(key);
    if (v.is_unsupplied()) return dflt;
    if (!v.is_fixnum() || v.as_fixnum() < least)
      throw_wrong_type(I, "ergo-genplan", least > 0 ? "exact-positive-integer?" : "exact-nonnegative-integer?", v);
    return v.as_fixnum();
  };
  o.states = count("states", 10, 1);
  o.steps = count("steps", 30, 0);
  o.deep = kw.flag("deep?", true);
  o.loop = kw.flag("loop?", false);
  if (kw.has("draw?")) o.draw = kw.get("draw?");
  o.loose = kw.flag("loose?", true);
  Value prune = kw.get("prune");
  if (!prune.is_unsupplied()) o.prune = prune;
  planner_check_thunk(I, "ergo-genplan", "goal", goal);
  if (!(is_pair(acts) || acts.is_null())) planner_check_thunk(I, "ergo-genplan", "actions", acts);
  if (!o.prune.is_false()) planner_check_thunk(I, "ergo-genplan", "prune", o.prune);

  PlannerScope scope(I);
  WorldTable wt(I, o.loose ? WorldTable::Order::Loose : WorldTable::Order::Tight);
  if (!ergo_state(I).multi()) throw_exn(I, ExnKind::Fail, "States have not been initialized");
  BeliefSets sets(I, wt);
  int32_t start = sets.belief_of(ergo_state(I).states);

  int64_t t0 = plan_clock_ms();
  Port& err = I.error_port();
  err.write("Searching for a plan of size ");
  GenPlanner planner(I, scope, sets, goal, acts, o, wt, start);
  ProgressLine progress(I, "ergo-genplan", true);
  planner.progress = &progress;
  bool found = false;
  for (int64_t st = o.deep ? 1 : o.states; st <= o.states && !found; ++st) {
    progress.clear();
    progress.set_detail("plan size " + std::to_string(st));
    err.write(std::to_string(st) + " ");
    err.flush();
    found = planner.search(int32_t(std::min<int64_t>(st, INT32_MAX)));
  }
  progress.clear();
  err.write("\nConsidered " + std::to_string(planner.candidates) + " sensing outcomes from actions\n");
  if (!found) return kFalse;
  Value plan = plan_to_list(I, planner.plan_, [&](int32_t x) { return wt.action(x); },
                            [&](int32_t r) { return wt.result(r); });
  RootedValue keep(I.heap, plan);
  err.write("Plan found after " + std::to_string(plan_clock_ms() - t0) + " ms.\n");
  scope.restore();
  if (o.draw.is_true()) draw_plan(I, plan, o.draw);
  return keep.get();
}

}  // namespace ergo
