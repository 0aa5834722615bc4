// gendo.cpp — ergo-gendo: a knowledge-based program run offline over every sensing outcome, made into an FSA plan.
#include <algorithm>
#include <string>

#include "ergo/bat.hpp"
#include "ergo/fsa.hpp"
#include "ergo/machine.hpp"
#include "ergo/planners.hpp"
#include "ergo/progress_line.hpp"
#include "ergo/search_record.hpp"
#include "ergo/program.hpp"
#include "ergo/states.hpp"
#include "data/equal.hpp"
#include "runtime/keyword_args.hpp"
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
  explicit GendoBranches(Interp& I)
      : I(I), E(ergo_state(I)), wt_(I, WorldTable::Order::Loose, false), sets_(I, wt_) {}

  bool legal(Value a) override { return wt_.legal(sets_.belief_of(E.states), wt_.intern_action(a)); }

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
};

// ---------------------------------------------------------------------------
// From chains to an FSA plan
// ---------------------------------------------------------------------------
//
// Plan state q must account for a set of chain suffixes: at q = 0 all of
// them must be empty; at q > 0 none may be, they must begin with q's action
// (the plan's, if it has one already), and for each of their distinct
// sensing results r (in order of first appearance) the suffixes after r must
// be accounted for by the state the plan goes to on r: its transition if it
// has one, else each state 0..n (n+1 too while the plan is smaller than the
// limit) with a new transition. As in genplan.cpp, this runs as a machine
// with success frames, choice points and arenas. The limit grows until a
// plan is found.

class ChainPlanner {
 public:
  ChainPlanner(Interp& I) : I(I), actions_(I.heap), results_(I.heap) {}

  // Read the chains (a list of lists a1 r1 a2 r2 ...).
  void add_chains(Value chains);
  bool all_empty() const;
  bool search(int32_t max_states);

  PlanTrail plan_;
  ProgressLine* progress = nullptr;  // counts the plan states visited
  Value action(int32_t a) const { return actions_[size_t(a)]; }
  Value result(int32_t r) const { return results_[size_t(r)]; }

 private:
  struct Link {
    int32_t act, r;
  };
  struct Ref {  // the suffix of chain c from step pos
    int32_t c, pos;
  };
  struct Frame {  // the results of a state still to account for
    int32_t parent, q, act, rs_from, rs_to, idx, chs_from, chs_to;
  };
  struct ChoicePoint {
    int32_t plan_len, frames, refs, rs;
    int32_t n, q, act, r, next, last, k, chs_from, chs_to;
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
  std::vector<Frame> frames_;
  std::vector<ChoicePoint> cps_;
};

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

bool ChainPlanner::search(int32_t max_states) {
  plan_.truncate(0);
  refs_.clear();
  rs_.clear();
  frames_.clear();
  cps_.clear();
  for (int32_t c = 0; c + 1 < int32_t(starts_.size()); ++c) refs_.push_back(Ref{c, 0});

  enum class Op { State, Results, Succ, Fail };
  int32_t q = 1, n = 1, k = -1, chs_from = 0, chs_to = int32_t(refs_.size());
  int32_t act = 0, rs_from = 0, rs_to = 0, idx = 0;
  Op op = Op::State;
  for (;;) {
    switch (op) {
      case Op::State: {
        // registers q n k chs
        progress->step(frames_.size());
        bool any_empty = false, any_left = false;
        for (int32_t i = chs_from; i < chs_to; ++i) {
          if (refs_[size_t(i)].pos == chain_len(refs_[size_t(i)].c)) any_empty = true;
          else any_left = true;
        }
        if (q == 0) {
          op = any_left ? Op::Fail : Op::Succ;
          break;
        }
        if (any_empty || chs_from == chs_to) {
          op = Op::Fail;
          break;
        }
        act = link(refs_[size_t(chs_from)])->act;
        int32_t fixed = plan_.act_of(q);
        if (fixed >= 0 && fixed != act) {
          op = Op::Fail;
          break;
        }
        // the distinct results (equal?), first appearances first
        rs_from = int32_t(rs_.size());
        for (int32_t i = chs_from; i < chs_to; ++i) {
          int32_t r = link(refs_[size_t(i)])->r;
          bool seen = false;
          for (int32_t j = rs_from; j < int32_t(rs_.size()) && !seen; ++j)
            seen = result_class_[size_t(rs_[size_t(j)])] == result_class_[size_t(r)];
          if (!seen) rs_.push_back(r);
        }
        rs_to = int32_t(rs_.size());
        idx = 0;
        op = Op::Results;
        break;
      }
      case Op::Results: {
        // registers q act rs idx chs n k
        if (idx == rs_to - rs_from) {
          op = Op::Succ;
          break;
        }
        int32_t r = rs_[size_t(rs_from + idx)];
        frames_.push_back(Frame{k, q, act, rs_from, rs_to, idx + 1, chs_from, chs_to});
        int32_t kstar = int32_t(frames_.size()) - 1;
        // the suffixes after r (the same result, eq?)
        int32_t sub_from = int32_t(refs_.size());
        for (int32_t i = chs_from; i < chs_to; ++i) {
          Ref x = refs_[size_t(i)];
          if (link(x)->r == r) refs_.push_back(Ref{x.c, x.pos + 1});
        }
        int32_t sub_to = int32_t(refs_.size());
        int32_t target = plan_.next_of(q, r);
        if (target < 0) {
          int32_t last = n < max_states ? n + 1 : n;
          if (last > 0)
            cps_.push_back(ChoicePoint{int32_t(plan_.size()), int32_t(frames_.size()), int32_t(refs_.size()),
                                       int32_t(rs_.size()), n, q, act, r, 1, last, kstar, sub_from, sub_to});
          plan_.add(q, 0, act, r);
          target = 0;
        }
        q = target;
        k = kstar;
        chs_from = sub_from;
        chs_to = sub_to;
        op = Op::State;
        break;
      }
      case Op::Succ: {
        if (k < 0) return true;
        const Frame& f = frames_[size_t(k)];
        q = f.q;
        act = f.act;
        rs_from = f.rs_from;
        rs_to = f.rs_to;
        idx = f.idx;
        chs_from = f.chs_from;
        chs_to = f.chs_to;
        k = f.parent;
        op = Op::Results;
        break;
      }
      case Op::Fail: {
        if (cps_.empty()) return false;
        ChoicePoint& cp = cps_.back();
        plan_.truncate(size_t(cp.plan_len));
        frames_.resize(size_t(cp.frames));
        refs_.resize(size_t(cp.refs));
        rs_.resize(size_t(cp.rs));
        int32_t pos = cp.next++;
        int32_t from_q = cp.q, a = cp.act, r = cp.r;
        n = std::max(cp.n, pos);
        k = cp.k;
        chs_from = cp.chs_from;
        chs_to = cp.chs_to;
        if (pos == cp.last) cps_.pop_back();
        plan_.add(from_q, pos, a, r);
        q = pos;
        op = Op::State;
        break;
      }
    }
  }
}

}  // namespace

// (ergo-gendo program #:states #:draw? #:why)
Value p_ergo_gendo(Interp& I, Value* a, int argc) {
  FluentsShownScope shown(ergo_state(I));
  KeywordArgs kw(I, "ergo-gendo", a, argc, {"states", "draw?", "why"});
  if (kw.positional() != 1) throw_arity(I, a[-1], a, argc);
  Value program = a[0];
  if (!is_program(program)) throw_exn(I, ExnKind::Fail, "Argument to ergo-gendo is not an ERGO program");
  int64_t max_states = 40;
  Value sv = kw.get("states");
  if (!sv.is_unsupplied()) {
    if (!sv.is_fixnum() || sv.as_fixnum() < 0) throw_wrong_type(I, "ergo-gendo", "exact-nonnegative-integer?", sv);
    max_states = sv.as_fixnum();
  }
  Value draw = kw.has("draw?") ? kw.get("draw?") : kTrue;
  ErgoState& E = ergo_state(I);
  if (!E.multi()) throw_exn(I, ExnKind::Fail, "States have not been initialized");

  int64_t t0 = plan_clock_ms();
  GendoBranches branches(I);
  Value chains;
  {
    WhyScope why(I, kw.flag("why", false));  // #:why: explain why the program was not successful
    chains = run_program(I, program, DoMode::Branching, nullptr, &branches);
  }
  RootedValue keep_chains(I.heap, chains);
  Port& err = I.error_port();
  if (chains.is_false()) {
    err.write("Program was not successful\n");
    return kFalse;
  }
  size_t nchains = 0;
  for (Value l = chains; is_pair(l); l = cdr(l)) ++nchains;
  err.write("Program produced " + std::to_string(nchains) + " chains\n");

  ChainPlanner cp(I);
  ProgressLine progress(I, "ergo-gendo", true);
  cp.progress = &progress;
  cp.add_chains(chains);
  Value plan = kFalse;
  if (cp.all_empty()) {
    plan = kNull;
  } else {
    for (int64_t maxq = 0; maxq < max_states; ++maxq) {
      progress.set_detail("plan size " + std::to_string(maxq));
      if (cp.search(int32_t(std::min<int64_t>(maxq, INT32_MAX)))) {
        plan = plan_to_list(I, cp.plan_, [&](int32_t x) { return cp.action(x); },
                            [&](int32_t r) { return cp.result(r); });
        break;
      }
    }
  }
  progress.clear();
  if (plan.is_false()) return kFalse;
  RootedValue keep(I.heap, plan);
  err.write("Plan found after " + std::to_string(plan_clock_ms() - t0) + " ms.\n");
  if (draw.is_true() && !plan.is_null()) draw_plan(I, plan, draw);
  return keep.get();
}

}  // namespace ergo
