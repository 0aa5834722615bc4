// bat.hpp — basic action theories: fluents, actions, the state, and the trail of fluent changes.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "core/interp.hpp"

namespace ergo {

// An Action object (Type::Action) is the definition made by define-action:
//   vals [name (symbol), prerequisite procedure or #f, sensing procedure or #f,
//         effects: Vector of (fluent cell, procedure) pairs laid out flat]
//   raw  ActionInfo
// Each procedure takes the action's parameters. Effects are simultaneous
// (all new values computed in the old state) unless `sequential`.
enum ActionVal : uint32_t { kActName = 0, kActPrereq, kActSensing, kActEffects, kActValCount };
struct ActionInfo {
  bool sequential;
};

// The state of the ERGO engine for one Interp.
//
// Fluents are ordinary global variables (cells flagged kCellFluent), read at
// the speed of any global. The state is the values of all fluents; with
// define-states there are many states (see states.hpp, issue 4), and then the
// fluents hold the values of whichever state is being evaluated.
//
// The trail: while a search has a choice point to return to (trail_on),
// every change of a fluent records (cell, old value); backtracking to a
// choice point undoes the entries above the mark it saved, newest first.
// Without a choice point nothing can be undone by search, so nothing is
// recorded. ergo-do and save-state-excursion restore fluents from a snapshot.
class ErgoState : public Interp::Extension, public RootScanner {
 public:
  explicit ErgoState(Interp& I);
  ~ErgoState() override;

  Interp& I;

  // --- fluents ---
  std::vector<Value> fluents;  // cells, in definition order
  bool is_fluent(Value symbol) const;
  void register_fluent(Value symbol);  // errors as the book's BAT-ERROR
  // Store a new fluent value, trailing the old one when a search may undo it.
  void set_fluent(Value cell, Value v) {
    if (trail_on) {
      trail_.push_back(cell);
      trail_.push_back(cell_value(cell));
    }
    I.heap.store(cell.as_object(), &cell_value(cell), v);
  }
  // All fluent values, in the book's current-state order (last defined first).
  Value current_state_vector();
  void restore_state_vector(Value v);
  RootedValues snapshot() const;  // definition order
  void restore_snapshot(const RootedValues& s);

  // --- actions ---
  std::unordered_map<uint64_t, Value> actions;  // symbol bits -> Action object
  Value action_definition(Value action);        // #f when no define-action made it
  // legal-action?: the value of the prerequisite, #t when there is none.
  Value legal(Value action);
  // change-state: apply the effects (trailed).
  void change_state(Value action);
  // The sensing result of an action in the current state (#f if none defined).
  Value sensing_value(Value action);

  // --- trail ---
  // Entries are pairs (cell, old value); an empty cell slot stands for the
  // list of states. The trail is scanned incrementally by the collector.
  bool trail_on = false;
  size_t trail_mark() const { return trail_.size(); }
  void undo_to(size_t mark);
  // Forget entries above mark without undoing them (a committed step).
  void commit_to(size_t mark) { trail_.truncate(mark); }
  // Record the list of states before replacing it (define-states).
  void trail_states() {
    if (trail_on) {
      trail_.push_back(Value());
      trail_.push_back(states);
    }
  }

  // --- program construction ---
  // :begin builds atomic sequences until a :conc or :monitor starts running,
  // and ergo-do resets it (the book's ergo-begin-atomic!).
  bool begin_atomic = true;

  // Multiple states (define-states): #f in single-state mode.
  Value states = kFalse;

  void scan_roots(Heap& heap) override;

  // The actions whose prerequisite or effects are being evaluated
  // (innermost last), and what part: errors raised there name the action.
  std::vector<std::pair<Value, const char*>> action_context;
  void add_context(Value exn_payload);

 private:
  AppendOnlyRoots trail_;
  void apply_effects(Value action);
  // apply a definition's procedure to the action's arguments
  Value call_with_args(Value proc, Value action);
};

ErgoState& ergo_state(Interp& I);

void register_bat(Interp& I);

}  // namespace ergo
