// genplan.cpp — ergo-genplan: FSA plans over belief states, by depth-first search with iterative deepening.
#include <algorithm>
#include <string>

#include "ergo/bat.hpp"
#include "ergo/fsa.hpp"
#include "ergo/fsa_search.hpp"
#include "ergo/fsa_steps.hpp"
#include "ergo/planners.hpp"
#include "ergo/worlds.hpp"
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
// previous one; a failure backtracks to the latest alternative. The search
// itself is FsaSearch (fsa_search.hpp); GenPlanner supplies the nodes, and
// keeps the history of a path in an arena that choice points truncate. No
// recursion, no Scheme allocation.
namespace {

// The node of genplan's search: the belief state b, the steps d left, the
// history h of the path (an index into the history arena, -1 at the root).
struct GenNode {
  int32_t b, d, h;
};
// An action's outcomes at a node: the groups of its partition of b, and the
// steps and history its successors share.
struct GenOutcomes {
  int32_t groups, d, h;
};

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
  using Node = GenNode;
  using Outcomes = GenOutcomes;
  struct Mark {
    int32_t hnodes;
  };

  GenPlanner(Interp& I, PlannerScope& scope, BeliefSets& sets, Value goal, Value acts, const Options& o,
             WorldTable& wt, int32_t start_belief)
      : I(I), scope_(scope), sets_(sets), goal_(goal), acts_(acts), o_(o), wt_(wt), start_belief_(start_belief) {}

  // The node of plan state 1: the belief the planner was called in, all
  // the steps, no history.
  Node start() {
    hnodes_.clear();
    return Node{start_belief_, int32_t(std::min<int64_t>(o_.steps, INT32_MAX)), -1};
  }

  uint64_t candidates = 0;  // the outcomes considered, for the report

  // The planner's part of FsaSearch (fsa_search.hpp), as GenSteps below.
  Mark mark() const { return Mark{int32_t(hnodes_.size())}; }
  void reset(const Mark& m) { hnodes_.resize(size_t(m.hnodes)); }
  Visit visit(int32_t q, const Node& x) {
    if (q == 0 || wt_.belief_size(x.b) == 0) return wt_.goal_known(x.b, goal_) ? Visit::Succeed : Visit::Fail;
    if (pruned() || x.d == 0 || visited(q, x.b, x.h)) return Visit::Fail;
    return Visit::Expand;
  }
  void actions(int32_t q, const Node& x, int32_t fixed, std::vector<int32_t>& out);
  int32_t apply(int32_t q, const Node& x, int32_t act, Outcomes* out) {
    if (!wt_.legal(x.b, act)) return -1;
    out->groups = wt_.partition(x.b, act);
    push_history(q, x.b, x.h);
    out->h = int32_t(hnodes_.size()) - 1;
    out->d = x.d - 1;
    return wt_.group_count(out->groups);
  }
  int32_t outcome(const Outcomes& o, int32_t idx, Node* next) {
    WorldTable::Group g = wt_.group(o.groups, idx);
    ++candidates;
    *next = Node{g.b, o.d, o.h};
    return g.r;
  }

 private:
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
  bool visited(int32_t q, int32_t b, int32_t h) const;
  bool pruned();

  Interp& I;
  PlannerScope& scope_;
  BeliefSets& sets_;
  Value goal_, acts_;
  const Options& o_;
  WorldTable& wt_;
  int32_t start_belief_;

  std::vector<HNode> hnodes_;
  std::vector<int32_t> list_acts_;  // the actions, when given as a list
  bool acts_listed_ = false;
};

// The planner's steps, as FsaSearch calls them.
using GenSteps = FsaSteps<GenPlanner, &GenPlanner::visit, &GenPlanner::actions, &GenPlanner::apply,
                          &GenPlanner::outcome, &GenPlanner::mark, &GenPlanner::reset>;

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

// q's action if the plan has one; else the actions given, or those the
// actions procedure returns when called with the worlds of b as the
// possible states.
void GenPlanner::actions(int32_t q, const Node& x, int32_t fixed, std::vector<int32_t>& out) {
  if (fixed >= 0) {
    out.push_back(fixed);
    return;
  }
  if (is_pair(acts_) || acts_.is_null()) {
    if (!acts_listed_) {
      for (Value l = acts_; is_pair(l); l = cdr(l)) list_acts_.push_back(wt_.intern_action(car(l)));
      acts_listed_ = true;
    }
    out.insert(out.end(), list_acts_.begin(), list_acts_.end());
    return;
  }
  Value l = sets_.call_with(x.b, acts_);
  wt_.forget_loaded();
  Value t = l;
  while (is_pair(t)) t = cdr(t);
  if (!t.is_null()) throw_wrong_type(I, "ergo-genplan", "list?", l);
  for (; is_pair(l); l = cdr(l)) out.push_back(wt_.intern_action(car(l)));
}

}  // namespace

// (ergo-genplan goal actions #:states #:deep? #:steps #:prune #:loop? #:draw? #:loose?)
Value p_ergo_genplan(Interp& I, Value* a, int argc) {
  FluentsShownScope shown(ergo_state(I));
  PlannerArgs kw(I, "ergo-genplan", a, argc, {"states", "deep?", "steps", "prune", "loop?", "draw?", "loose?"});
  if (kw.positional() != 2) throw_arity(I, a[-1], a, kw.positional());
  Value goal = a[0], acts = a[1];
  GenPlanner::Options o;
  o.states = kw.count("states", 10, 1);
  o.steps = kw.count("steps", 30, 0);
  o.deep = kw.flag("deep?", true);
  o.loop = kw.flag("loop?", false);
  o.draw = kw.draw();
  o.loose = kw.flag("loose?", true);
  Value prune = kw.get("prune");
  if (!prune.is_unsupplied()) o.prune = prune;
  planner_check_thunk(I, "ergo-genplan", "goal", goal);
  if (!(is_pair(acts) || acts.is_null())) planner_check_thunk(I, "ergo-genplan", "actions", acts);
  if (!o.prune.is_false()) planner_check_thunk(I, "ergo-genplan", "prune", o.prune);

  PlannerScope scope(I);
  WorldTable wt(I, o.loose ? WorldTable::Order::Loose : WorldTable::Order::Tight);
  planner_check_states(I);
  BeliefSets sets(I, wt);
  int32_t start = sets.belief_of(ergo_state(I).states);

  int64_t t0 = plan_clock_ms();
  Port& err = error_port(I);
  err.write("Searching for a plan of size ");
  GenPlanner planner(I, scope, sets, goal, acts, o, wt, start);
  FsaSearch<GenSteps> search{GenSteps(planner)};
  ProgressLine progress(I, "ergo-genplan", true);
  search.set_progress(&progress);
  bool found = false;
  for (int64_t st = o.deep ? 1 : o.states; st <= o.states && !found; ++st) {
    progress.clear();
    progress.set_detail("plan size " + std::to_string(st));
    err.write(std::to_string(st) + " ");
    err.flush();
    found = search.search(int32_t(std::min<int64_t>(st, INT32_MAX)), planner.start());
  }
  progress.clear();
  err.write("\nConsidered " + std::to_string(planner.candidates) + " sensing outcomes from actions\n");
  if (!found) return kFalse;
  scope.restore();
  return report_plan(I, search.plan(), [&](int32_t x) { return wt.action(x); },
                     [&](int32_t r) { return wt.result(r); }, t0, o.draw);
}

}  // namespace ergo
