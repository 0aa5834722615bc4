// fsa_steps.hpp — what a planner hands the FSA plan search (fsa_search.hpp): its node types and its steps.
#pragma once

#include <cstdint>
#include <vector>

namespace ergo {

// What a planner says of a node: it succeeds, fails, or is expanded.
enum class Visit { Succeed, Fail, Expand };

// A planner's part of FsaSearch: its types Node, Outcomes and Mark (small
// copyable structs) and six member functions, named by the template
// arguments (so that the search, which calls them directly, knows no
// planner by name):
//   Mark mark() const;                     void reset(const Mark&);
//   Visit visit(int32_t q, const Node&);   // Succeed, Fail or Expand
//   void actions(int32_t q, const Node&, int32_t fixed, std::vector<int32_t>& out);  // appends
//   int32_t apply(int32_t q, const Node&, int32_t act, Outcomes* out);  // outcomes, or -1: not applicable
//   int32_t outcome(const Outcomes&, int32_t idx, Node* next);          // the result r of outcome idx
// A choice point takes the planner's arenas back to the Mark it saved.
template <class Planner, auto VisitF, auto ActionsF, auto ApplyF, auto OutcomeF, auto MarkF, auto ResetF>
class FsaSteps {
 public:
  using Node = typename Planner::Node;
  using Outcomes = typename Planner::Outcomes;
  using Mark = typename Planner::Mark;

  explicit FsaSteps(Planner& planner) : p_(&planner) {}

  Mark mark_arenas() const { return (p_->*MarkF)(); }
  void reset_arenas(const Mark& m) const { (p_->*ResetF)(m); }
  Visit visit_node(int32_t q, const Node& x) const { return (p_->*VisitF)(q, x); }
  void list_actions(int32_t q, const Node& x, int32_t fixed, std::vector<int32_t>& out) const {
    (p_->*ActionsF)(q, x, fixed, out);
  }
  int32_t apply_action(int32_t q, const Node& x, int32_t act, Outcomes* out) const { return (p_->*ApplyF)(q, x, act, out); }
  int32_t take_outcome(const Outcomes& o, int32_t idx, Node* next) const { return (p_->*OutcomeF)(o, idx, next); }

 private:
  Planner* p_;
};

}  // namespace ergo
