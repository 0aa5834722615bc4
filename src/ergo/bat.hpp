// bat.hpp — basic action theories: fluents, actions, the state, and the trail of fluent changes.
#pragma once

#include <initializer_list>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/segmented_roots.hpp"
#include "core/interp.hpp"
#include "ergo/types.hpp"
#include "ergo/states.hpp"

namespace ergo {

struct SearchReport;  // search_record.hpp

// An Action object (kTypeAction) is the definition made by define-action:
//   vals [name (symbol), prerequisite procedure or #f, sensing procedure or #f,
//         effects: Vector of (fluent cell, procedure) pairs laid out flat]
//   raw  ActionInfo
// Each procedure takes the action's parameters. Effects are simultaneous
// (all new values computed in the old state) unless `sequential`.
// With define-states, the same parts run once over all states, each as a
// procedure whose first argument is the StateSet (see bat_forms.cpp):
//   multi-prereq   (S a ...) -> the prerequisite known in every state
//   multi-sensing  (S B a ...) -> puts the sensing result of each state in B
//   multi-effects  (S B a ...) -> puts the new value of each effect fluent in B
enum ActionVal : uint32_t {
  kActName = 0,
  kActPrereq,
  kActSensing,
  kActEffects,
  kActMultiPrereq,
  kActMultiSensing,
  kActMultiEffects,
  kActValCount
};
struct ActionInfo {
  bool sequential;
};

// The state of the ERGO engine for one Interp.
//
// Fluents are ordinary global variables (cells flagged kCellFluent), read at
// the speed of any global. The state is the values of all fluents; with
// define-states there are many states (`states` is a StateSet, see
// states.hpp), and then the fluent cells hold the values of whichever state
// is being evaluated: they are a window on the set, loaded untrailed.
//
// The trail: while a search has a choice point to return to (trail_on),
// every change of a fluent records (cell, old value); backtracking to a
// choice point undoes the entries above the mark it saved, newest first.
// Without a choice point nothing can be undone by search, so nothing is
// recorded. ergo-do and save-state-excursion restore fluents from a snapshot.
class ErgoState;
// A planner's run: hide_fluents does nothing meanwhile (see there).
struct FluentsShownScope {
  explicit FluentsShownScope(ErgoState& e);
  ~FluentsShownScope();
  ErgoState& E;
};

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
  // The Action object of an action (a symbol or a list headed by one), #f
  // when no define-action made it. A step looks its action up two or three
  // times, so lookups go through a small direct-mapped cache in front of the
  // table (hits and misses alike); defining an action empties the cache.
  Value action_definition(Value action) {
    Value name = is_pair(action) ? car(action) : action;
    ActionCacheEntry& e = action_cache_[(name.bits() >> 3) % kActionCacheSize];
    if (e.key == name.bits() && e.key != 0) return e.def;
    return action_definition_slow(name);
  }
  void define_action(Value symbol, Value def);
  // legal-action?: the value of the prerequisite, #t when there is none.
  // With several states: known in every state (the value in the last
  // state, or #f).
  Value legal(Value action);
  // change-state: apply the effects (trailed). With several states: in
  // every state, replacing the set (set_states).
  void change_state(Value action);
  // The sensing result of an action in the current state (#f if none
  // defined); with several states, the list of its possible values.
  Value sensing_value(Value action);

  // --- several states (states.hpp) ---
  // True after define-states: `states` is a StateSet.
  bool multi() const { return !states.is_false(); }
  // After define-states, and when a loop over the states is done, the cells
  // of the fluents that vary by state (those with a column) hold kUndefined:
  // a fluent read outside known?, possible-values, belief, the sampling forms
  // or an action (a student's mistake) then takes the VM's unbound-variable
  // path, which Interp::throw_undefined_global turns into an error naming
  // the mistake (see hidden_fluent). Loops over states load every cell they
  // read (states.hpp), so they never see kUndefined; the fast path of a
  // global read is unchanged.
  void hide_fluents();
  // While a planner runs (FluentsShownScope), the planner loads the cells
  // itself and caches what they hold: hide_fluents leaves them alone.
  int planners_running = 0;
  // Undo hide_fluents where a new definition starts from the cells
  // (define-states, define-fluents): they hold the first state again (#f
  // when there is none).
  void show_fluents();
  // Is symbol a fluent whose cell hide_fluents emptied?
  bool hidden_fluent(Value symbol) const;
  // Replace the set of states, recording the old one on the trail.
  void set_states(Value s) {
    trail_states();
    states = s;
  }
  // The index in `fluents` of a fluent's cell (SIZE_MAX if it is none).
  size_t fluent_index(Value cell) const {
    auto it = fluent_index_.find(cell.bits());
    return it == fluent_index_.end() ? SIZE_MAX : it->second;
  }
  // define-states in progress: one column per fluent (states_forms.cpp).
  std::vector<std::unique_ptr<ColumnBuilder>> building;
  bool building_on = false;
  size_t building_weight = SIZE_MAX;  // the weight fluent when it is not collected (1.0 everywhere)
  // Index in `fluents` of the fluent `weight` (SIZE_MAX until define-states
  // makes it).
  size_t weight_index = SIZE_MAX;
  // Is action legal in every state of set (which is not installed)? The
  // value of the prerequisite in the last state, or #f.
  Value legal_in(Value set, Value action);
  // The set after the effects of action in every state of set (set is not
  // installed, the result neither): unchanged fluents share their columns.
  Value effects_in(Value set, Value action);
  // The sensing result of action in each state of set: a column
  // (states.hpp), #f in every state when the action has no #:sensing.
  // Evaluated before the effects, as the book says.
  Value sensing_column(Value set, Value action);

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
  // The body of a :when, :unless or :while with several parts is built by
  // %p-then (program.cpp) inside the node's chooser. While the machine calls
  // a chooser, then_slot points at a place of the machine's: %p-then leaves
  // the rest of the body there (the parts after the first, as one program)
  // and returns the first part, so that no sequence node is built for a
  // body the machine takes apart at once. At any other time then_slot is
  // null and %p-then builds the sequence as :begin does. The slot is used
  // once (%p-then empties then_slot) and the machine takes the rest only
  // from the call that gave it the first part.
  struct ThenSlot {
    Value first = kFalse;  // what %p-then returned
    Value rest = kFalse;   // the rest of the body, #f until %p-then fills it
    bool atomic = true;    // begin_atomic when it was filled
  };
  ThenSlot* then_slot = nullptr;

  // The possible states (define-states): #f while there is one state.
  Value states = kFalse;
  // Whether define-states has run: known?, possible-values and the other
  // knowledge forms are errors before it, as in the original system.
  bool states_defined = false;

  void scan_roots(Heap& heap) override;

  // --- searches (search_record.hpp) ---
  std::unique_ptr<SearchReport> last_search;  // the last search that was not inside another, for ,why
  bool why_asked = false;                     // #:why of the search procedure running
  std::shared_ptr<SearchReport> inner_search; // the last nested search that found nothing, for the one around it
  int searches_running = 0;                   // searches in progress (the inner ones are nested)
  bool progress_line_live = false;            // a ProgressLine may be drawn (progress_line.hpp)

  // The actions whose prerequisite or effects are being evaluated
  // (innermost last), and what part: errors raised there name the action.
  std::vector<std::pair<Value, const char*>> action_context;
  void add_context(Value exn_payload);

 private:
  SegmentedRoots trail_;
  std::unordered_map<uint64_t, Value> actions_;  // symbol bits -> Action object (a root)
  struct ActionCacheEntry {
    uint64_t key = 0;  // symbol bits; 0 is empty. Symbols never move, and
                       // an action's symbol stays alive in its Action object
    Value def;         // the entry of actions_, or #f; rooted by actions_
  };
  static constexpr size_t kActionCacheSize = 64;
  ActionCacheEntry action_cache_[kActionCacheSize];
  Value action_definition_slow(Value name);
  std::unordered_map<uint64_t, size_t> fluent_index_;  // cell bits -> index in fluents
  void apply_effects(Value action);
  // The effects of action when every one is a leaf of its arguments
  // (Vm::leaf_value): computed without a call, and so without an error to
  // name the action in. False, with nothing changed, when one is not.
  bool apply_leaf_effects(Value action);
  // apply a definition's procedure to the action's arguments
  Value call_with_args(Value proc, Value action, std::initializer_list<Value> before = {});
};

ErgoState& ergo_state(Interp& I);

void register_bat(Interp& I);

}  // namespace ergo
