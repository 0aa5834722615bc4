// fsa_search.hpp — the explicit-stack search for an FSA plan that ergo-genplan and ergo-gendo share, generic in the planner's steps.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "ergo/fsa.hpp"
#include "ergo/fsa_steps.hpp"
#include "ergo/progress_line.hpp"

namespace ergo {

// The search for an FSA plan of at most max_states plan states (the book's
// Sections 12.4.2 and 12.5). A node is a plan state q together with what
// the planner knows there (its Node). The planner says whether a node
// succeeds, fails, or is expanded. An expanded node tries its actions in
// turn (the plan's action at q, if it has one, is passed as `fixed`); an
// applicable action has outcomes, each a sensing result r and the Node that
// follows, and all of them must be solved, each in the plan left by the
// previous one. For outcome r the plan's transition from q on r is taken if
// there is one, else each plan state q' in 0..n (n the largest state so
// far, and n+1 while the plan has fewer than max_states states), adding the
// transition (q q' a r).
//
// This is the book's continuation-passing search run as a machine: success
// continuations are frames (the outcomes of a node still to solve), failure
// continuations are choice points on a stack. A choice point takes the plan
// trail, the frames, the action lists and the planner's own arenas (its
// Mark) back to their sizes at its creation. No recursion.
//
// The planner's part is an FsaSteps (fsa_steps.hpp): its node types and
// its steps as function objects, so that this search knows no planner.
template <class Steps>
class FsaSearch {
  using Node = typename Steps::Node;
  using Outcomes = typename Steps::Outcomes;
  using Mark = typename Steps::Mark;

 public:
  explicit FsaSearch(const Steps& steps) : p_(steps) {}

  // Search from plan state 1 with node start; the plan found is in plan().
  bool search(int32_t max_states, const Node& start);
  const PlanTrail& plan() const { return plan_; }
  // Count the nodes visited on this progress line (a long search's, on a terminal).
  void set_progress(ProgressLine* progress) { progress_ = progress; }

 private:
  struct Frame {  // the outcomes of a node still to solve
    int32_t parent, q, act, idx, count;
    Outcomes outcomes;
  };
  enum class CpKind : uint8_t { Action, Target };
  struct ChoicePoint {
    CpKind kind;
    int32_t plan_len, frames, acts;  // sizes to truncate back to
    Mark mark;
    int32_t n, q, k;
    Node node;
    int32_t next, last;  // Action: positions in acts_; Target: plan states
    int32_t act, r;      // Target: the transition being given a target
  };

  void push_cp(CpKind kind, int32_t n, int32_t q, int32_t k, const Node& node, int32_t next, int32_t last,
               int32_t act = 0, int32_t r = 0) {
    cps_.push_back(ChoicePoint{kind, int32_t(plan_.size()), int32_t(frames_.size()), int32_t(acts_.size()),
                               p_.mark_arenas(), n, q, k, node, next, last, act, r});
  }

  Steps p_;
  ProgressLine* progress_ = nullptr;
  PlanTrail plan_;
  std::vector<Frame> frames_;
  std::vector<ChoicePoint> cps_;
  std::vector<int32_t> acts_;  // the actions tried at nodes, in slices
};

template <class Steps>
bool FsaSearch<Steps>::search(int32_t max_states, const Node& start) {
  plan_.truncate(0);
  frames_.clear();
  cps_.clear();
  acts_.clear();

  enum class Op { Visit, Apply, Outcomes, Succ, Fail };
  // registers: the node (q, node), the largest plan state n, the frame k to
  // return to; at an action, act and its outcomes (idx of count)
  int32_t q = 1, n = 1, k = -1, act = 0, idx = 0, count = 0;
  Node node = start;
  Outcomes outcomes{};
  Op op = Op::Visit;
  for (;;) {
    switch (op) {
      case Op::Visit: {
        if (progress_) progress_->step(frames_.size());
        Visit v = p_.visit_node(q, node);
        if (v != Visit::Expand) {
          op = v == Visit::Succeed ? Op::Succ : Op::Fail;
          break;
        }
        int32_t from = int32_t(acts_.size());
        p_.list_actions(q, node, plan_.act_of(q), acts_);
        int32_t to = int32_t(acts_.size());
        if (from == to) {
          op = Op::Fail;
          break;
        }
        if (from + 1 < to) push_cp(CpKind::Action, n, q, k, node, from + 1, to);
        act = acts_[size_t(from)];
        op = Op::Apply;
        break;
      }
      case Op::Apply: {
        count = p_.apply_action(q, node, act, &outcomes);
        idx = 0;
        op = count < 0 ? Op::Fail : Op::Outcomes;
        break;
      }
      case Op::Outcomes: {
        if (idx == count) {
          op = Op::Succ;
          break;
        }
        frames_.push_back(Frame{k, q, act, idx + 1, count, outcomes});
        k = int32_t(frames_.size()) - 1;
        int32_t r = p_.take_outcome(outcomes, idx, &node);
        int32_t target = plan_.next_of(q, r);
        if (target < 0) {
          int32_t last = n < max_states ? n + 1 : n;
          if (last > 0) push_cp(CpKind::Target, n, q, k, node, 1, last, act, r);
          plan_.add(q, 0, act, r);
          target = 0;
        }
        q = target;
        op = Op::Visit;
        break;
      }
      case Op::Succ: {
        if (k < 0) return true;
        const Frame& f = frames_[size_t(k)];
        q = f.q;
        act = f.act;
        idx = f.idx;
        count = f.count;
        outcomes = f.outcomes;
        k = f.parent;
        op = Op::Outcomes;
        break;
      }
      case Op::Fail: {
        if (cps_.empty()) return false;
        ChoicePoint& cp = cps_.back();
        plan_.truncate(size_t(cp.plan_len));
        frames_.resize(size_t(cp.frames));
        acts_.resize(size_t(cp.acts));
        p_.reset_arenas(cp.mark);
        int32_t pos = cp.next++;
        n = cp.n;
        q = cp.q;
        k = cp.k;
        node = cp.node;
        if (cp.kind == CpKind::Action) {
          act = acts_[size_t(pos)];
          if (cp.next == cp.last) cps_.pop_back();
          op = Op::Apply;
        } else {
          int32_t a = cp.act, r = cp.r;
          if (pos == cp.last) cps_.pop_back();
          plan_.add(q, pos, a, r);
          n = std::max(n, pos);
          q = pos;
          op = Op::Visit;
        }
        break;
      }
    }
  }
}

}  // namespace ergo
