// print_graph.hpp — the printer's first pass: cycles, shared parts, and what print style must construct.
#pragma once

#include <cstdint>
#include <vector>

#include "core/interp.hpp"

namespace ergo {

// Does the printer descend into v? Pairs, vectors, boxes, hash tables, and
// structs whose fields are printed (transparent or prefab).
bool print_is_compound(Value v);

// Before printing, Racket walks the value once (depth first: car before cdr,
// elements in order, hash values before keys) to find
//
//  * cycles: when one exists, every part reached more than once gets a label
//    and prints as #n=... the first time and #n# afterwards (with
//    show_sharing, the print-graph parameter, shared parts are labelled even
//    without a cycle);
//  * in print style, the compound values that cannot be written as a quoted
//    datum because they contain a transparent struct: those print in
//    constructor notation, (list 1 (pt 2 3)), instead of '(...).
//
// PrintGraph holds the result. Its table is keyed by object address: the
// objects stay alive and in place while the value being printed is alive,
// because the collector never moves objects and printing allocates none.
class PrintGraph {
 public:
  PrintGraph(Interp& I, Value root, bool quoting, bool show_sharing);
  PrintGraph(const PrintGraph&) = delete;
  PrintGraph& operator=(const PrintGraph&) = delete;

  // Print style: must this compound be printed as a constructor expression?
  bool needs_constructor(Value v) const;

  // --- labels -----------------------------------------------------------------
  bool has_labels() const { return labels_active_; }
  // The label of v, or -1.
  int label_of(Value v) const;
  // The number printed for a defined label, or -1 while it is undefined.
  int label_number(int label) const { return labels_[size_t(label)].number; }
  // Define a label at its first printing. Racket's write, display and print
  // number labels in the order the first pass found them shared
  // (by_discovery); pretty-print numbers them in printing order.
  int define_label(int label, bool by_discovery);

  // The pretty-printer tries a one-line layout and may throw it away; the
  // labels it defined meanwhile must then become undefined again.
  struct Checkpoint {
    size_t log_size;
    int next_number;
  };
  Checkpoint checkpoint() const { return {definition_log_.size(), next_number_}; }
  void rollback(Checkpoint c);

 private:
  enum State : uint8_t { kInProgress, kDone, kDoneEscapes, kMarked };
  struct Slot {
    const Object* key = nullptr;
    State state = kInProgress;
    bool escapes = false;  // print style: needs constructor notation
    bool mark_escapes = false;
    int32_t label = -1;
  };
  struct Label {
    int32_t number = -1;
  };

  bool analyse_acyclic(Interp& I, Value root);
  void analyse(Interp& I, Value root);
  // The slot of o (inserted when absent: *fresh is set).
  Slot& slot(const Object* o, bool* fresh);
  const Slot* lookup(const Object* o) const;
  // Result for a value met during the walk: does it escape? Pushes new
  // compounds on the work stack instead (returns false for them).
  bool meet(Value v, RootedValues& stack, std::vector<uint32_t>& cursors, std::vector<uint8_t>& esc);

  bool quoting_;
  bool show_sharing_;
  bool found_cycle_ = false;
  bool labels_active_ = false;
  std::vector<Slot> slots_;  // open addressing, power-of-two size
  size_t used_ = 0;
  std::vector<Label> labels_;
  std::vector<int> definition_log_;
  int next_number_ = 0;
};

}  // namespace ergo
