// gendo.cpp — ergo-gendo: a knowledge-based program run offline over every sensing outcome, made into an FSA plan.
#include <algorithm>
#include <string>

#include "ergo/bat.hpp"
#include "ergo/fsa.hpp"
#include "ergo/fsa_search.hpp"
#include "ergo/fsa_steps.hpp"
#include "ergo/machine.hpp"
#include "ergo/planners.hpp"
#include "ergo/progress_line.hpp"
#include "ergo/search_record.hpp"
#include "ergo/program.hpp"
#include "ergo/states.hpp"
#include "data/equal.hpp"
#include "data/port.hpp"

namespace ergo {

namespace {

// ---------------------------------------------------------------------------
// Running the program (the book's Section 12.5)
// ---------------------------------------------------------------------------
//
// The program runs in the machine's branching mode: at each action, the
// possible states are split by the action's sensing result, and the rest of
// the program runs for each group with the group as the possible states.
// The groups are solved largest first (equal sizes in the order their
// results first appear). Each group completing the program leaves a chain
// (a1 r1 a2 r2 ...): its actions and the sensing results that led there.

//
// What an action does in each state is found, and remembered, through a
// WorldTable: each state is a world, each set of possible states a belief.

class GendoBranches : public BranchHooks {
 public:
  explicit GendoBranches(Interp& I) : I(I), E(ergo_state(I)), wt_(I, WorldTable::Order::Loose, false), sets_(I, wt_) {}

  bool legal(Value a) override {
    // the same action asked again in the same set of states (a program
    // trying the same actions in each group): one lookup
    uint64_t set = E.states.bits();
    LegalSlot& slot = legal_[size_t(((set >> 4) * 0x9e3779b97f4a7c15ULL ^ (a.bits() >> 4)) * 0xff51afd7ed558ccdULL >>
                                    (64 - kLegalBits))];
    if (slot.set == set && slot.action == a.bits()) return slot.legal;
    int32_t id = wt_.intern_action(a);
    bool ok = wt_.legal(sets_.belief_of(E.states), id);
    if (wt_.action(id) == a) slot = LegalSlot{set, a.bits(), ok};
    return ok;
  }

  Value split(Value a) override {
    int32_t b = sets_.belief_of(E.states);
    int32_t off = wt_.partition(b, wt_.intern_action(a));
    int32_t ng = wt_.group_count(off);
    Value groups = I.make_vector(size_t(ng), kFalse);
    RootedValue keep(I.heap, groups);
    for (int32_t j = 0; j < ng; ++j) {
      WorldTable::Group g = wt_.group(off, j);
      Value set = sets_.set_of(g.b);
      Value pair = I.heap.cons(wt_.result(g.r), set);
      I.heap.store(as_generic(groups), &vector_data(groups)[j], pair);
    }
    return keep.get();
  }

 private:
  Interp& I;
  ErgoState& E;
  WorldTable wt_;
  BeliefSets sets_;
  // legal() by (set of states, action object), for the objects that stand
  // for their actions in wt_: those and the sets live as long as the
  // table, so no other object can take an address a slot names
  static constexpr int kLegalBits = 12;
  struct LegalSlot {
    uint64_t set = 0, action = 0;
    bool legal = false;
  };
  std::vector<LegalSlot> legal_ = std::vector<LegalSlot>(size_t(1) << kLegalBits);
};

// ---------------------------------------------------------------------------
// From chains to an FSA plan
// ---------------------------------------------------------------------------
//
// Plan state q must account for a set of chain suffixes: at q = 0 all of
// them must be empty; at q > 0 none may be, they must begin with q's action
// (the plan's, if it has one already), and for each of their distinct
// sensing results r (in order of first appearance) the suffixes after r must
// be accounted for by the state the plan goes to on r. The search is
// FsaSearch (fsa_search.hpp), as for ergo-genplan; a node is a slice of
// suffixes in an arena that choice points truncate. The limit grows until a
// plan is found.

// A node: the chain suffixes refs_[from, to).
struct ChainNode {
  int32_t from, to;
};
// q's action at a node: its distinct results rs_[rs_from, rs_to), and the
// node's suffixes they split.
struct ChainOutcomes {
  int32_t rs_from, rs_to, chs_from, chs_to;
};

class ChainPlanner {
 public:
  using Node = ChainNode;
  using Outcomes = ChainOutcomes;
  struct Mark {
    int32_t refs, rs;
  };

  ChainPlanner(Interp& I) : I(I), actions_(I.heap), results_(I.heap) {}

  // Read the chains (a list of lists a1 r1 a2 r2 ...).
  void add_chains(Value chains);
  bool all_empty() const;
  // The node of plan state 1: every chain from its start.
  Node start();

  Value action(int32_t a) const { return actions_[size_t(a)]; }
  Value result(int32_t r) const { return results_[size_t(r)]; }

  // The planner's part of FsaSearch (fsa_search.hpp), as ChainSteps below.
  Mark mark() const { return Mark{int32_t(refs_.size()), int32_t(rs_.size())}; }
  void reset(const Mark& m) {
    refs_.resize(size_t(m.refs));
    rs_.resize(size_t(m.rs));
  }
  Visit visit(int32_t q, const Node& x) const;
  void actions(int32_t q, const Node& x, int32_t fixed, std::vector<int32_t>& out) const {
    int32_t act = link(refs_[size_t(x.from)])->act;
    if (fixed < 0 || fixed == act) out.push_back(act);
  }
  int32_t apply(int32_t q, const Node& x, int32_t act, Outcomes* out);
  int32_t outcome(const Outcomes& o, int32_t idx, Node* next);

 private:
  struct Link {
    int32_t act, r;
  };
  struct Ref {  // the suffix of chain c from step pos
    int32_t c, pos;
  };

  int32_t intern_action(Value a);
  int32_t intern_result(Value r);
  const Link* link(const Ref& x) const { return &links_[size_t(starts_[size_t(x.c)] + x.pos)]; }
  int32_t chain_len(int32_t c) const { return starts_[size_t(c) + 1] - starts_[size_t(c)]; }

  Interp& I;
  RootedValues actions_, results_;
  std::vector<int32_t> result_class_;  // the first result equal? to each
  std::vector<Link> links_;
  std::vector<int32_t> starts_{0};

  std::vector<Ref> refs_;
  std::vector<int32_t> rs_;
};

// The planner's steps, as FsaSearch calls them.
using ChainSteps = FsaSteps<ChainPlanner, &ChainPlanner::visit, &ChainPlanner::actions, &ChainPlanner::apply,
                            &ChainPlanner::outcome, &ChainPlanner::mark, &ChainPlanner::reset>;

int32_t ChainPlanner::intern_action(Value a) {
  for (size_t i = 0; i < actions_.size(); ++i)
    if (equal(I, actions_[i], a)) return int32_t(i);
  actions_.push_back(a);
  return int32_t(actions_.size() - 1);
}

int32_t ChainPlanner::intern_result(Value r) {
  for (size_t i = 0; i < results_.size(); ++i)
    if (results_[i] == r) return int32_t(i);
  int32_t cls = int32_t(results_.size());
  for (size_t i = 0; i < results_.size(); ++i)
    if (equal(I, results_[i], r)) {
      cls = result_class_[i];
      break;
    }
  results_.push_back(r);
  result_class_.push_back(cls);
  return int32_t(results_.size() - 1);
}

void ChainPlanner::add_chains(Value chains) {
  for (Value l = chains; is_pair(l); l = cdr(l)) {
    for (Value c = car(l); is_pair(c) && is_pair(cdr(c)); c = cdr(cdr(c)))
      links_.push_back(Link{intern_action(car(c)), intern_result(car(cdr(c)))});
    starts_.push_back(int32_t(links_.size()));
  }
}

bool ChainPlanner::all_empty() const {
  for (size_t c = 0; c + 1 < starts_.size(); ++c)
    if (chain_len(int32_t(c)) > 0) return false;
  return true;
}

ChainPlanner::Node ChainPlanner::start() {
  refs_.clear();
  rs_.clear();
  for (int32_t c = 0; c + 1 < int32_t(starts_.size()); ++c) refs_.push_back(Ref{c, 0});
  return Node{0, int32_t(refs_.size())};
}

Visit ChainPlanner::visit(int32_t q, const Node& x) const {
  bool any_empty = false, any_left = false;
  for (int32_t i = x.from; i < x.to; ++i) {
    if (refs_[size_t(i)].pos == chain_len(refs_[size_t(i)].c)) any_empty = true;
    else any_left = true;
  }
  if (q == 0) return any_left ? Visit::Fail : Visit::Succeed;
  if (any_empty || x.from == x.to) return Visit::Fail;
  return Visit::Expand;
}

int32_t ChainPlanner::apply(int32_t q, const Node& x, int32_t act, Outcomes* out) {
  // the distinct results (equal?), first appearances first
  int32_t rs_from = int32_t(rs_.size());
  for (int32_t i = x.from; i < x.to; ++i) {
    int32_t r = link(refs_[size_t(i)])->r;
    bool seen = false;
    for (int32_t j = rs_from; j < int32_t(rs_.size()) && !seen; ++j)
      seen = result_class_[size_t(rs_[size_t(j)])] == result_class_[size_t(r)];
    if (!seen) rs_.push_back(r);
  }
  *out = Outcomes{rs_from, int32_t(rs_.size()), x.from, x.to};
  return out->rs_to - out->rs_from;
}

int32_t ChainPlanner::outcome(const Outcomes& o, int32_t idx, Node* next) {
  int32_t r = rs_[size_t(o.rs_from + idx)];
  // the suffixes after r (the same result, eq?)
  int32_t from = int32_t(refs_.size());
  for (int32_t i = o.chs_from; i < o.chs_to; ++i) {
    Ref x = refs_[size_t(i)];
    if (link(x)->r == r) refs_.push_back(Ref{x.c, x.pos + 1});
  }
  *next = Node{from, int32_t(refs_.size())};
  return r;
}

}  // namespace

// (ergo-gendo program #:states #:draw?)
Value p_ergo_gendo(Interp& I, Value* a, int argc) {
  FluentsShownScope shown(ergo_state(I));
  PlannerArgs kw(I, "ergo-gendo", a, argc, {"states", "draw?", "why"});
  if (kw.positional() != 1) throw_arity(I, a[-1], a, kw.positional());
  Value program = a[0];
  if (!is_program(program)) throw_exn(I, ExnKind::Fail, "Argument to ergo-gendo is not an ERGO program");
  int64_t max_states = kw.count("states", 40, 0);
  Value draw = kw.draw();
  planner_check_states(I);

  int64_t t0 = plan_clock_ms();
  GendoBranches branches(I);
  Value chains;
  {
    WhyScope why(I, kw.flag("why", false));  // #:why: explain why the program was not successful
    chains = run_program(I, program, DoMode::Branching, nullptr, &branches);
  }
  RootedValue keep_chains(I.heap, chains);
  Port& err = error_port(I);
  if (chains.is_false()) {
    err.write("Program was not successful\n");
    return kFalse;
  }
  size_t nchains = 0;
  for (Value l = chains; is_pair(l); l = cdr(l)) ++nchains;
  err.write("Program produced " + std::to_string(nchains) + " chains\n");

  ChainPlanner planner(I);
  planner.add_chains(chains);
  FsaSearch<ChainSteps> search{ChainSteps(planner)};
  ProgressLine progress(I, "ergo-gendo", true);
  search.set_progress(&progress);
  auto action = [&](int32_t x) { return planner.action(x); };
  auto result = [&](int32_t r) { return planner.result(r); };
  if (planner.all_empty()) return report_plan(I, PlanTrail(), action, result, t0, kFalse);
  for (int64_t maxq = 0; maxq < max_states; ++maxq) {
    progress.set_detail("plan size " + std::to_string(maxq));
    if (search.search(int32_t(std::min<int64_t>(maxq, INT32_MAX)), planner.start())) {
      progress.clear();
      return report_plan(I, search.plan(), action, result, t0, draw);
    }
  }
  return kFalse;
}

}  // namespace ergo
