// machine.cpp — the ERGO search machine: program nodes, success and failure continuations, the trail.
#include "ergo/machine.hpp"

#include "ergo/bat.hpp"
#include "ergo/program.hpp"
#include "ergo/search_record.hpp"
#include "print/printer.hpp"
#include "read/reader.hpp"
#include "runtime/keyword_args.hpp"
#include "data/port.hpp"
#include "data/procs.hpp"
#include "vm/vm.hpp"

namespace ergo {

// The machine follows the book's continuation semantics exactly, as a loop
// instead of nested calls. Its registers are the program to run, the success
// continuation (what to do when that program has made its step or finished:
// it receives the remaining program, or #f when nothing remains), the failure
// continuation (where to backtrack), and the history of actions.
//
// Both continuations are immutable linked frames (ErgoFrame objects), so a
// choice point captures them by reference. (One exception: backtracking to
// a choice point of :choose or :for-some with alternatives left moves it to
// the next one in place, since then nothing but fail_ leads to it. In a
// branching run too: the kSplit entries that hold failure continuations are
// those made since the choice point, which restore_to has just dropped; a
// split made before it cannot lead to it.) A choice point also
// records the trail mark and the history length; backtracking to it undoes
// the fluent changes above the mark. No C++ recursion happens per step:
// Scheme code (conditions, action expressions, procedures returning
// programs) is called through Interp::apply and returns before the next
// step, or, when it is a leaf (one fixnum operation of constants, fluents
// and variables: Vm::leaf_value), is evaluated without a call.
//
// A step (:act, :test) that starts an atomic sequence is made at once, and
// the rest of the sequence runs after it with the same continuations: no
// success frame is pushed only to be popped by the step (run_seq_now).
//
// Sequences are atomic (the continuation runs the rest at once) until a :conc
// or :monitor starts; then they are divisible: after each part the remaining
// program is handed to the success continuation, which is where :conc
// interleaves and :monitor runs its monitors.

namespace {

enum FrameKind : int {
  // success frames (operands in brackets; see frame_kind below)
  kSuccTop,     // end of the program: the final action of the mode
  kSuccAtomic,  // [p2, next]: run p2 (after the remaining program, if any)
  kSuccPlus,    // [p, next], small = a Compose: hand next the remaining program composed with p
  // failure frames
  kFailBottom,  // no alternative left
  kFailPost,    // [thunk, next]: (:<< ...) code, then keep failing
  kFailChoose,  // [thunks, succ, next, mark, hist], small = the index: the next alternative of :choose
  kFailChooseSteps,  // [parts, succ, next, mark, hist, rest], small = the index: the next
                     // alternative of a :choose of steps that starts an atomic sequence
                     // (see run_choose_steps); `rest` runs after the step
  kFailConc,    // [b1, b2, succ, next, mark, hist]: let b2 take the first step instead
  kFailForSome, // [elements, body, succ, next, mark, hist]: the next element
  kFailStar,    // [body, count, succ, next, mark, hist]: one more repetition
  // history entries of branching execution (not continuations):
  kSplit,       // [groups, index, succ, fail, mark]: the action split the
                // states into groups (a vector of (result . states)); this
                // history holds group `index`; succ and fail are the
                // continuations at the action, mark the trail before it
};

// How kSuccPlus composes the remaining program c with its p.
enum Compose : int {
  kComposeSeq,      // (divisible sequence c p)
  kComposeConc,     // (conc2 c p): c stepped last, so it is tried first
  kComposeMonitor,  // (monitor2 p c): run the monitor p before c's next step
};

// A frame is an ErgoFrame object whose vals are its operands; the header's
// payload holds its kind (bits 0-7), whether a failure frame is or leads to
// a choice point (bit 8), and a small number of some kinds (bits 16-47:
// the next alternative of kFailChoose, the composition of kSuccPlus). A
// pending choice point of a :choose costs a 56-byte kFailChoose frame; of a
// :choose of steps followed by the rest of an atomic sequence, a 64-byte
// kFailChooseSteps frame and no success frame.
inline int frame_kind(Value f) { return int(as_generic(f)->payload() & 0xff); }
inline Value fop(Value f, int i) { return as_generic(f)->vals[i]; }
inline bool has_choice(Value fail) { return (as_generic(fail)->payload() >> 8) & 1; }
inline uint32_t frame_small(Value f) { return uint32_t(as_generic(f)->payload() >> 16); }

class Machine {
 public:
  Machine(Interp& I, DoMode mode, OnlineHooks* online, BranchHooks* branch, size_t trail_base)
      : I(I), E(ergo_state(I)), vm_(vm_of(I)), mode_(mode), online_(online), branch_(branch), trail_base_(trail_base), hist_(I.heap),
        splits_(I.heap), chains_(I.heap),
        rec_(I, branch ? "ergo-gendo" : "ergo-do", mode == DoMode::First || mode == DoMode::Count || branch) {
    if (online) rec_.set_online();
  }

  Value run(Value program);
  // The run is over with this result: record it (search_record.hpp).
  void finish(Value result) { rec_.finish(mode_ == DoMode::Count ? result.as_fixnum() > 0 : !result.is_false()); }

 private:
  // What the loop of run does next: run prog_, hand c_ to succ_, backtrack
  // to fail_, or return.
  enum class Next { Run, Succ, Fail, Done };

  Value frame(FrameKind k, bool choice, std::initializer_list<Value> ops, uint32_t small = 0) {
    Generic* g = I.heap.make_generic(kTypeErgoFrame, uint32_t(ops.size()), 0);
    g->set_payload(uint64_t(k) | uint64_t(choice) << 8 | uint64_t(small) << 16);
    uint32_t i = 0;
    for (Value v : ops) g->vals[i++] = v;
    return Value::object(g);
  }
  void set_fail(Value f) {
    fail_ = f;
    // a branching run goes back to its splits through the trail
    E.trail_on = has_choice(f) || branch_;
  }
  Value mark() const { return Value::fixnum(int64_t(E.trail_mark())); }
  // The history length a choice point restores; in a branching run, with
  // the number of chains completed in the high bits.
  Value hist_len() const { return Value::fixnum(int64_t(hist_.size()) | int64_t(chains_.size()) << 32); }
  // Back to a choice point: undo the fluents and the history.
  void restore_to(Value mark, Value hlen) {
    E.undo_to(size_t(mark.as_fixnum()));
    int64_t h = hlen.as_fixnum();
    hist_.truncate(size_t(h & 0xffffffff));
    if (branch_) {
      splits_.truncate(size_t(h & 0xffffffff));
      chains_.truncate(size_t(h >> 32));
    }
  }

  // A thunk's value; straight-line thunks (a constant, a fluent, a
  // comparison) are evaluated without entering the VM (Vm::leaf_value).
  Value call0(Value thunk) {
    Value v;
    if (vm_.leaf_value(thunk, nullptr, 0, &v)) return v;
    return vm_.apply(thunk, nullptr, 0);
  }
  Value program_of(Value p, const char* who) {
    check_program(I, who, p);
    return p;
  }
  Value program_from(Value thunk, const char* who) { return program_of(call0(thunk), who); }
  // Part i of a :choose, :conc or :monitor: a thunk, or the constant program
  // it would return (thunk_vector in program.cpp).
  Value part_program(Value parts, size_t i, const char* who) {
    Value t = vector_data(parts)[i];
    return is_program(t) ? t : program_from(t, who);
  }
  // Run the sequence (p1 p2), as a Seq node of them would run, without the node.
  void run_seq(Value p1, Value p2, bool atomic) {
    succ_ = atomic ? frame(kSuccAtomic, false, {p2, succ_}) : frame(kSuccPlus, false, {p2, succ_}, kComposeSeq);
    prog_ = p1;
  }
  // Run the sequence (p1 p2) now: what the machine does next. When p1 is a
  // step (:act or :test) of an atomic sequence, the step is made at once
  // and p2 runs after it with the same continuations, without the success
  // frame that would only hand it p2 (a step succeeds with nothing left).
  // Not in a branching run, where a step records its continuation (kSplit).
  Next run_seq_now(Value p1, Value p2, bool atomic) {
    if (atomic && !branch_ && prog_kind(p1) == ProgKind::Choose && is_choice_of_steps(prog_op(p1, 0)))
      return run_choose_steps(prog_op(p1, 0), 0, p2);
    if (atomic && !branch_ && is_step_node(p1)) {
      Next n = run_step_node(p1);
      if (n == Next::Succ) {
        prog_ = p2;
        return Next::Run;
      }
      return n;
    }
    run_seq(p1, p2, atomic);
    return Next::Run;
  }
  static bool is_step_node(Value p) { return prog_kind(p) == ProgKind::Act || prog_kind(p) == ProgKind::Test; }
  // The parts of a :choose (thunk_vector) are all constant steps: (:choose
  // (:act a) (:act b)).
  static bool is_choice_of_steps(Value parts) {
    size_t n = vector_length(parts);
    for (size_t i = 0; i < n; ++i)
      if (!is_program(vector_data(parts)[i]) || !is_step_node(vector_data(parts)[i])) return false;
    return n > 0;
  }
  // Alternative i of a :choose of steps, then rest, as run_seq_now runs a
  // step: one kFailChooseSteps choice point for the alternatives after i
  // (in place when backtracking gets there, as kFailChoose) and no success
  // frame. fail_ is the choice point of alternative i when i > 0.
  Next run_choose_steps(Value parts, uint32_t i, Value rest) {
    size_t n = vector_length(parts);
    if (i == 0 && n > 1) {
      set_fail(frame(kFailChooseSteps, true, {parts, succ_, fail_, mark(), hist_len(), rest}, 1));
    } else if (i > 0) {
      Value f = fail_;
      if (i + 1 < n) as_generic(f)->set_payload(uint64_t(kFailChooseSteps) | uint64_t(1) << 8 | uint64_t(i + 1) << 16);
      else set_fail(fop(f, 2));
    }
    Next next = run_step_node(vector_data(parts)[i]);
    if (next != Next::Succ) return next;
    prog_ = rest;
    return Next::Run;
  }
  // An :act or :test node: its step. Succ (with nothing left) or Fail.
  Next run_step_node(Value p);
  // Call the chooser of a :when, :unless or :while node, lending it slot
  // (ErgoState::then_slot) for a body of several parts.
  Value call_chooser(Value chooser, ErgoState::ThenSlot& slot) {
    // a chooser whose condition is a leaf and whose body is constant (a
    // loop's condition on a fluent) needs no call, and then no slot
    Value v;
    if (vm_.leaf_value(chooser, nullptr, 0, &v)) return v;
    struct Lend {
      ErgoState& E;
      ErgoState::ThenSlot* saved;
      ~Lend() { E.then_slot = saved; }
    } lend{E, E.then_slot};
    E.then_slot = &slot;
    return vm_.apply(chooser, nullptr, 0);
  }
  Value as_element_list(Value v, const char* who);
  // The entries of r as a list, oldest first; with release, r is emptied as
  // the list grows (its chunks freed), so the two are never both whole.
  Value list_of(SegmentedRoots& r, bool release);
  Value compose(int how, Value c, Value p);

  // A step: the action a (or #f for a test) is performed if legal.
  Next step(Value action);
  // Element e of a :for-some: its body to run next. A body of just
  // (:act v) (acts: the node's flag) is the step itself, taken here as the
  // :act node would take it; the node is made only when a failure must be
  // recorded with its thunk.
  Next for_some_element(Value body, Value e, bool acts);
  Next final();
  // Branching runs: enter group `index` of a split made at history position
  // pos (the history is cut back there), with the continuations of the split.
  void enter_group(size_t pos, Value action, Value groups, int64_t index, Value succ, Value fail);
  Next branch_final();

  Interp& I;
  ErgoState& E;
  Vm& vm_;  // of the thread running the machine: calls from the machine go straight to it
  DoMode mode_;
  OnlineHooks* online_;
  BranchHooks* branch_;
  size_t trail_base_;  // trail entries below belong to an enclosing search

  Value prog_, succ_, fail_, c_;
  SegmentedRoots hist_;    // actions performed, oldest first
  SegmentedRoots splits_;  // branching: the kSplit entry of each action of hist_
  SegmentedRoots chains_;  // branching: the chains of the groups completed
  Value result_ = kFalse;
  int64_t count_ = 0;
  SearchRecorder rec_;
  // A branch fails here: tell the recorder (online, the path is what was done).
  void why(FailCause c, Value subject = kFalse, Value proc = kFalse) {
    rec_.failed(c, online_ ? rec_.performed_count() : hist_.size(), [this](size_t i) { return hist_[i]; }, subject,
                proc);
  }
};

Machine::Next Machine::for_some_element(Value body, Value e, bool acts) {
  if (!acts || is_procedure_value(I, e)) {  // (a procedure: the :act node's error)
    prog_ = program_of(I.call1(body, e), ":for-some");
    return Next::Run;
  }
  Next next = step(e);
  // a failure with the fresh thunk of the node's (:act v) is often just counted
  if (next == Next::Fail && !rec_.failed_fresh(online_ ? rec_.performed_count() : hist_.size())) {
    Value node = program_of(I.call1(body, e), ":for-some");
    why(FailCause::Prereq, e, prog_op(node, 0));
  }
  return next;
}

Value Machine::as_element_list(Value v, const char* who) {
  if (v.is_fixnum()) {
    // a count n means 0..n-1
    Value l = kNull;
    for (int64_t i = v.as_fixnum() - 1; i >= 0; --i) l = I.heap.cons(Value::fixnum(i), l);
    return l;
  }
  Value t = v;
  while (is_pair(t)) t = cdr(t);
  if (!t.is_null()) throw_wrong_type(I, who, "(or/c list? exact-nonnegative-integer?)", v);
  return v;
}

Value Machine::list_of(SegmentedRoots& r, bool release) {
  Value l = kNull;  // on the C++ stack: a root
  for (size_t i = r.size(); i-- > 0;) {
    l = I.heap.cons(r[i], l);
    if (release && i % SegmentedRoots::kChunk == 0) r.truncate(i);
  }
  return l;
}

Value Machine::compose(int how, Value c, Value p) {
  switch (how) {
    case kComposeSeq: return make_seq(I, c, p, false);
    case kComposeConc: return make_program(I, ProgKind::Conc2, prog_name(c), {c, p});
    default: return make_program(I, ProgKind::Monitor2, prog_name(p), {p, c});
  }
}

Machine::Next Machine::step(Value a) {
  // A run may make millions of steps without entering the VM (its tests and
  // effects evaluated as leaves): breaks and the step budget are seen here.
  vm_.poll_safe_point();
  if (online_) online_->apply_exogenous();
  if (a.is_false()) {
    if (online_) {
      set_fail(frame(kFailBottom, false, {}));
      E.commit_to(trail_base_);
    }
    c_ = kFalse;
    return Next::Succ;
  }
  if (branch_ ? !branch_->legal(a) : E.legal(a).is_false()) return Next::Fail;
  if (branch_) {
    Value groups = branch_->split(a);
    enter_group(hist_.size(), a, groups, 0, succ_, fail_);
    rec_.step(hist_.size());
    return Next::Succ;
  }
  if (online_) {
    online_->send_endogenous(a);
    E.change_state(a);
    rec_.performed(a);
    // A step commits: nothing before it can be undone.
    set_fail(frame(kFailBottom, false, {}));
    E.commit_to(trail_base_);
  } else {
    E.change_state(a);
    hist_.push_back(a);
  }
  c_ = kFalse;
  rec_.step(hist_.size());
  return Next::Succ;
}

Machine::Next Machine::run_step_node(Value p) {
  if (prog_kind(p) == ProgKind::Test) {
    Value v = call0(prog_op(p, 0));
    if (!v.is_false()) return step(kFalse);
    why(FailCause::Test, kFalse, prog_op(p, 0));
    return Next::Fail;
  }
  Value a = call0(prog_op(p, 0));
  // (:act go!) where go! takes parameters gives the procedure that makes
  // go! actions: a mistake, not an action
  if (is_procedure_value(I, a))
    throw_contract(I, ":act", "expected an action, given a procedure: " + print_to_string(I, a, PrintStyle::Print) +
                                  "\n  (an action with parameters is written (:act (name arg ...)))");
  Next next = step(a);
  if (next == Next::Fail) why(FailCause::Prereq, a, prog_op(p, 0));
  return next;
}

void Machine::enter_group(size_t pos, Value a, Value groups, int64_t index, Value succ, Value fail) {
  hist_.truncate(pos);
  splits_.truncate(pos);
  Value entry = frame(kSplit, false, {groups, Value::fixnum(index), succ, fail, mark()});
  hist_.push_back(a);
  splits_.push_back(entry);
  E.set_states(cdr(vector_data(groups)[index]));
  c_ = kFalse;
}

// A group has completed the program: record its chain, then go on with the
// next group of the latest split that has one left. The next group runs
// from the split with the continuations it had there, so a failure of it
// backtracks to before the split: the groups are independent, and what the
// earlier ones chose cannot help a later one.
Machine::Next Machine::branch_final() {
  size_t n = hist_.size();
  Value chain = kNull;
  for (size_t i = n; i-- > 0;) {
    Value entry = splits_[i];
    Value groups = fop(entry, 0);
    Value r = car(vector_data(groups)[fop(entry, 1).as_fixnum()]);
    chain = I.heap.cons(r, chain);
    chain = I.heap.cons(hist_[i], chain);
  }
  chains_.push_back(chain);
  for (size_t i = n; i-- > 0;) {
    Value entry = splits_[i];
    Value groups = fop(entry, 0);
    int64_t index = fop(entry, 1).as_fixnum() + 1;
    if (size_t(index) >= vector_length(groups)) continue;
    E.undo_to(size_t(fop(entry, 4).as_fixnum()));
    succ_ = fop(entry, 2);
    set_fail(fop(entry, 3));
    enter_group(i, hist_[i], groups, index, succ_, fail_);
    return Next::Succ;
  }
  result_ = list_of(chains_, false);
  return Next::Done;
}

Machine::Next Machine::final() {
  switch (mode_) {
    case DoMode::Branching:
      return branch_final();
    case DoMode::First:
      result_ = list_of(hist_, true);
      return Next::Done;
    case DoMode::Count:
      ++count_;
      return Next::Fail;
    case DoMode::Online:
      result_ = kVoid;
      error_port(I).write("Online program complete\n");
      return Next::Done;
    case DoMode::Offline: {
      Value acts = list_of(hist_, false);
      RootedValue keep(I.heap, acts);
      std::string s = "\n";
      print_value(I, s, acts, PrintStyle::Display);
      s += "\nOK? (y or n) ";
      Port& out = output_port(I);
      out.write(s);
      out.flush();
      Port& in = *port_of(I.current_input());
      Reader reader(I, in, 0);
      Value answer = reader.read();
      if (answer == I.intern("y")) {
        result_ = keep.get();
        return Next::Done;
      }
      why(FailCause::Rejected);
      return Next::Fail;
    }
  }
  return Next::Done;
}

Value Machine::run(Value program) {
  prog_ = program;
  succ_ = frame(kSuccTop, false, {});
  set_fail(frame(kFailBottom, false, {}));
  c_ = kFalse;
  Next next = Next::Run;
  for (;;) {
    switch (next) {
      case Next::Run: {
        Value p = prog_;
        switch (prog_kind(p)) {
          case ProgKind::Nil:
            c_ = kFalse;
            next = Next::Succ;
            break;
          case ProgKind::Fail:
            why(FailCause::FailNode);
            next = Next::Fail;
            break;
          case ProgKind::Test:
          case ProgKind::Act:
            next = run_step_node(p);
            break;
          case ProgKind::Pre:
            call0(prog_op(p, 0));
            c_ = kFalse;
            next = Next::Succ;
            break;
          case ProgKind::Post:
            set_fail(frame(kFailPost, has_choice(fail_), {prog_op(p, 0), fail_}));
            c_ = kFalse;
            next = Next::Succ;
            break;
          case ProgKind::If:
            prog_ = program_of(I.call0(prog_op(p, 0)), ":if");
            break;
          case ProgKind::When:
          case ProgKind::Unless: {
            // the chooser gives the body, or #f when it is not taken
            ErgoState::ThenSlot slot;
            Value body = call_chooser(prog_op(p, 0), slot);
            if (body.is_false()) {
              c_ = kFalse;
              next = Next::Succ;
            } else if (!slot.rest.is_false() && body == slot.first) {
              next = run_seq_now(body, slot.rest, slot.atomic);  // the parts were checked
            } else {
              prog_ = program_of(body, prog_kind(p) == ProgKind::When ? ":when" : ":unless");
            }
            break;
          }
          case ProgKind::Delay:
            prog_ = program_from(prog_op(p, 0), ":let");
            break;
          case ProgKind::Seq:
            next = run_seq_now(prog_op(p, 0), prog_op(p, 1), prog_op(p, 2).is_true());
            break;
          case ProgKind::Choose: {
            Value thunks = prog_op(p, 0);
            size_t n = vector_length(thunks);
            if (n == 0) {
              next = Next::Fail;
              break;
            }
            if (n > 1) {
              set_fail(frame(kFailChoose, true, {thunks, succ_, fail_, mark(), hist_len()}, 1));
            }
            prog_ = part_program(thunks, 0, ":choose");
            break;
          }
          case ProgKind::Conc:
          case ProgKind::Monitor: {
            bool conc = prog_kind(p) == ProgKind::Conc;
            E.begin_atomic = false;
            Value thunks = prog_op(p, 0);
            size_t n = vector_length(thunks);
            RootedValues ps(I.heap);
            for (size_t i = 0; i < n; ++i) ps.push_back(part_program(thunks, i, conc ? ":conc" : ":monitor"));
            if (n == 0) {
              c_ = kFalse;
              next = Next::Succ;
              break;
            }
            Value acc = ps[n - 1];
            for (size_t i = n - 1; i-- > 0;)
              acc = make_program(I, conc ? ProgKind::Conc2 : ProgKind::Monitor2, prog_name(p), {ps[i], acc});
            prog_ = acc;
            break;
          }
          case ProgKind::Conc2: {
            // (:choose c1 c2): b1 takes the first step, or else b2 does
            Value b1 = prog_op(p, 0), b2 = prog_op(p, 1);
            set_fail(frame(kFailConc, true, {b1, b2, succ_, fail_, mark(), hist_len()}));
            succ_ = frame(kSuccPlus, false, {b2, succ_}, kComposeConc);
            prog_ = b1;
            break;
          }
          case ProgKind::Monitor2: {
            // (:begin p1 p2+), where p2+ runs p2 and then the monitor again
            Value p1 = prog_op(p, 0), p2 = prog_op(p, 1);
            Value after = make_program(I, ProgKind::AfterEach, prog_name(p), {p2, p1});
            prog_ = make_seq(I, p1, after, E.begin_atomic);
            break;
          }
          case ProgKind::AfterEach:
            succ_ = frame(kSuccPlus, false, {prog_op(p, 1), succ_}, kComposeMonitor);
            prog_ = prog_op(p, 0);
            break;
          case ProgKind::ForAll: {
            Value l = as_element_list(call0(prog_op(p, 0)), ":for-all");
            prog_ = make_program(I, ProgKind::ForAllRest, prog_name(p), {l, prog_op(p, 1)});
            break;
          }
          case ProgKind::ForAllRest: {
            Value l = prog_op(p, 0);
            if (!is_pair(l)) {
              c_ = kFalse;
              next = Next::Succ;
              break;
            }
            Value body = I.call1(prog_op(p, 1), car(l));
            check_program(I, ":for-all", body);
            Value rest = make_program(I, ProgKind::ForAllRest, prog_name(p), {cdr(l), prog_op(p, 1)});
            next = run_seq_now(body, rest, E.begin_atomic);
            break;
          }
          case ProgKind::ForSome: {
            Value l = as_element_list(call0(prog_op(p, 0)), ":for-some");
            if (!is_pair(l)) {
              why(FailCause::NoElement, kFalse, prog_op(p, 0));
              next = Next::Fail;
              break;
            }
            bool acts = prog_op(p, 2).is_true();
            if (is_pair(cdr(l))) {
              set_fail(frame(kFailForSome, true, {cdr(l), prog_op(p, 1), succ_, fail_, mark(), hist_len()}, acts));
            }
            next = for_some_element(prog_op(p, 1), car(l), acts);
            break;
          }
          case ProgKind::While: {
            // the chooser gives the body of the next round, or #f at the end;
            // a round may make no step (see step)
            vm_.poll_safe_point();
            ErgoState::ThenSlot slot;
            Value v = call_chooser(prog_op(p, 0), slot);
            if (v.is_false()) {
              c_ = kFalse;
              next = Next::Succ;
              break;
            }
            bool atomic = E.begin_atomic;
            if (!slot.rest.is_false() && v == slot.first) {
              // (body-first body-rest p) as ((body-first body-rest) p) runs
              run_seq(slot.rest, p, atomic);
              next = run_seq_now(v, prog_, slot.atomic);
              break;
            }
            Value body = program_of(v, prog_op(p, 1).is_true() ? ":until" : ":while");
            next = run_seq_now(body, p, atomic);
            break;
          }
          case ProgKind::Star:
            prog_ = make_program(I, ProgKind::StarDepth, prog_name(p), {prog_op(p, 0), Value::fixnum(0)});
            break;
          case ProgKind::StarDepth: {
            // (:choose (repeat i body) (star (+ i 1))); a round may make no step
            vm_.poll_safe_point();
            Value body = prog_op(p, 0);
            Value i = prog_op(p, 1);
            set_fail(frame(kFailStar, true, {body, Value::fixnum(i.as_fixnum() + 1), succ_, fail_, mark(), hist_len()}));
            prog_ = make_program(I, ProgKind::Repeat, prog_name(p), {body, i});
            break;
          }
          case ProgKind::Repeat: {
            int64_t i = prog_op(p, 1).as_fixnum();
            if (i == 0) {
              c_ = kFalse;
              next = Next::Succ;
              break;
            }
            Value body = program_from(prog_op(p, 0), ":star");
            Value rest = make_program(I, ProgKind::Repeat, prog_name(p), {prog_op(p, 0), Value::fixnum(i - 1)});
            next = run_seq_now(body, rest, E.begin_atomic);
            break;
          }
          case ProgKind::Wait: {
            Value secs = prog_op(p, 0).is_false() ? kFalse : call0(prog_op(p, 0));
            if (online_) online_->wait_for_exogenous(secs);
            next = step(kFalse);
            break;
          }
          case ProgKind::Search: {
            // find the actions offline first, then perform them one by one
            Value body = program_from(prog_op(p, 0), ":search");
            Value acts = run_program(I, body, DoMode::First, nullptr);
            if (acts.is_false()) {
              why(FailCause::SearchFailed, kFalse, prog_op(p, 0));
              next = Next::Fail;
              break;
            }
            RootedValue keep(I.heap, acts);
            Value name = prog_name(p);
            Value test = make_program(I, ProgKind::Test, name, {I.make_primitive_with_data(
                                                                   "search-result", [](Interp&, Value* a, int) {
                                                                     return primitive_data(a, 0);
                                                                   },
                                                                   0, 0, {keep.get()})});
            Value each = I.make_primitive_with_data(
                "search-step", [](Interp& I2, Value* a, int) {
                  Value act = a[0];
                  Value thunk = I2.make_primitive_with_data("search-action", [](Interp&, Value* b, int) {
                    return primitive_data(b, 0);
                  }, 0, 0, {act});
                  return make_program(I2, ProgKind::Act, kFalse, {thunk});
                },
                1, 1, {});
            Value list = acts.is_false() ? kNull : acts;
            Value all = make_program(I, ProgKind::ForAllRest, name, {list, each});
            prog_ = make_seq(I, test, all, E.begin_atomic);
            break;
          }
          default:
            throw_exn(I, ExnKind::Fail, "ergo-do: unknown program node");
        }
        break;
      }

      case Next::Succ: {
        Value f = succ_;
        switch (frame_kind(f)) {
          case kSuccTop:
            if (!c_.is_false()) {
              prog_ = c_;
              next = Next::Run;
            } else {
              next = final();
            }
            break;
          case kSuccAtomic:
            // the remaining program c_, if any, then p2: (c_ p2) atomic
            // would push this very frame again
            if (c_.is_false()) {
              prog_ = fop(f, 0);
              succ_ = fop(f, 1);
            } else {
              prog_ = c_;
            }
            next = Next::Run;
            break;
          case kSuccPlus:
            c_ = c_.is_false() ? fop(f, 0) : compose(int(frame_small(f)), c_, fop(f, 0));
            succ_ = fop(f, 1);
            break;
          default:
            throw_exn(I, ExnKind::Fail, "ergo-do: bad success continuation");
        }
        break;
      }

      case Next::Fail: {
        Value f = fail_;
        if (frame_kind(f) >= kFailChoose && frame_kind(f) <= kFailStar) rec_.backtrack();
        switch (frame_kind(f)) {
          case kFailBottom:
            if (online_) {
              error_port(I).write("WARNING: Online program failure\n");
              return kFalse;
            }
            if (mode_ == DoMode::Count) return Value::fixnum(count_);
            return kFalse;
          case kFailPost:
            set_fail(fop(f, 1));
            call0(fop(f, 0));
            break;
          case kFailChoose: {
            restore_to(fop(f, 3), fop(f, 4));
            Value thunks = fop(f, 0);
            uint32_t i = frame_small(f);
            succ_ = fop(f, 1);
            if (size_t(i + 1) < vector_length(thunks)) {
              // Only fail_ leads to f (the frames above it are gone): it
              // takes the next alternative in place (see the note at the top).
              as_generic(f)->set_payload(uint64_t(kFailChoose) | uint64_t(1) << 8 | uint64_t(i + 1) << 16);
            } else {
              set_fail(fop(f, 2));
            }
            prog_ = part_program(thunks, i, ":choose");
            next = Next::Run;
            break;
          }
          case kFailChooseSteps:
            restore_to(fop(f, 3), fop(f, 4));
            succ_ = fop(f, 1);
            next = run_choose_steps(fop(f, 0), frame_small(f), fop(f, 5));
            break;
          case kFailConc: {
            restore_to(fop(f, 4), fop(f, 5));
            set_fail(fop(f, 3));
            succ_ = frame(kSuccPlus, false, {fop(f, 0), fop(f, 2)}, kComposeConc);
            prog_ = fop(f, 1);
            next = Next::Run;
            break;
          }
          case kFailForSome: {
            restore_to(fop(f, 4), fop(f, 5));
            Value l = fop(f, 0);
            succ_ = fop(f, 2);
            bool acts = frame_small(f) != 0;
            if (is_pair(cdr(l))) {
              // only fail_ leads to f: it moves to the next element in place
              // (as kFailChoose's next alternative)
              I.heap.store(f.as_object(), &as_generic(f)->vals[0], cdr(l));
            } else {
              set_fail(fop(f, 3));
            }
            next = for_some_element(fop(f, 1), car(l), acts);
            break;
          }
          case kFailStar: {
            restore_to(fop(f, 4), fop(f, 5));
            set_fail(fop(f, 3));
            succ_ = fop(f, 2);
            prog_ = make_program(I, ProgKind::StarDepth, kFalse, {fop(f, 0), fop(f, 1)});
            next = Next::Run;
            break;
          }
          default:
            throw_exn(I, ExnKind::Fail, "ergo-do: bad failure continuation");
        }
        break;
      }

      case Next::Done:
        if (mode_ == DoMode::Count) return Value::fixnum(count_);
        return result_;
    }
  }
}

// (ergo-do [#:mode m] [#:rest seconds] program): #:rest is the pause of the
// 'out interfaces of an online run after each action (lib/ergo/online.scm).
Value p_ergo_do(Interp& I, Value* a, int n) {
  KeywordArgs kw(I, "ergo-do", a, n, {"mode", "rest", "why"});
  if (kw.positional() != 1) throw_arity(I, a[-1], a, kw.positional());
  Value program = a[0];
  Value mode = kw.has("mode") ? kw.get("mode") : I.intern("first");
  Value rest = kw.has("rest") ? kw.get("rest") : kFalse;
  bool why = kw.flag("why", false);
  if (!is_program(program)) throw_exn(I, ExnKind::Fail, "Argument to ergo-do is not an ERGO program");
  DoMode m;
  if (mode == I.intern("first")) m = DoMode::First;
  else if (mode == I.intern("offline")) m = DoMode::Offline;
  else if (mode == I.intern("count")) m = DoMode::Count;
  else if (mode == I.intern("online")) m = DoMode::Online;
  else
    throw_exn(I, ExnKind::Fail,
              print_to_string(I, mode, PrintStyle::Display) + " is incorrect mode of execution");
  WhyScope scope(I, why);  // #:why: explain on standard error if nothing is found
  if (m == DoMode::Online) {
    Value online = I.global_value("%ergo-do-online");
    if (online.is_undefined()) throw_exn(I, ExnKind::Fail, "ergo-do: online execution is not available");
    return I.call2(online, program, rest);
  }
  return run_program(I, program, m, nullptr);
}

}  // namespace

Value run_program(Interp& I, Value program, DoMode mode, OnlineHooks* online, BranchHooks* branch) {
  ErgoState& E = ergo_state(I);
  RootedValues saved = E.snapshot();
  size_t trail_base = E.trail_mark();
  bool saved_trail_on = E.trail_on;
  struct Restore {
    ErgoState& E;
    RootedValues& saved;
    size_t base;
    bool on;
    ~Restore() {
      E.undo_to(base);
      E.restore_snapshot(saved);
      E.trail_on = on;
    }
  } restore{E, saved, trail_base, saved_trail_on};
  E.begin_atomic = true;
  if ((mode == DoMode::Branching) != (branch != nullptr)) throw_exn(I, ExnKind::Fail, "ergo-do: bad branching run");
  Machine m(I, mode, online, branch, trail_base);
  Value result = m.run(program);
  m.finish(result);
  return result;
}

void register_machine(Interp& I) { I.define_primitive("ergo-do", p_ergo_do, 1, 7, kPrimKeywords); }

}  // namespace ergo
