// print_graph.cpp — the printer's first pass over a value: cycles, sharing, constructor notation.
#include "print/print_graph.hpp"

#include "data/hash.hpp"
#include "data/structs.hpp"

namespace ergo {

bool print_is_compound(Value v) {
  if (!v.is_object()) return false;
  switch (v.as_object()->type()) {
    case Type::Pair:
    case Type::Vector:
    case Type::Box:
    case Type::HashTable:
      return true;
    case Type::Struct: {
      const StructTypeInfo* info = struct_type_info(struct_type_of(v));
      return info->transparent || info->prefab;
    }
    default:
      return false;
  }
}

namespace {

// The entries of the hash table last asked about (child_of visits one table's
// entries in turn; the Values stay reachable through the table).
struct HashChildren {
  const Object* table = nullptr;
  std::vector<std::pair<Value, Value>> entries;
};

// The i-th value the first pass visits inside compound v, in Racket's order.
// Returns false after the last one.
bool child_of(Value v, uint32_t i, Value* out, HashChildren& hc) {
  switch (v.as_object()->type()) {
    case Type::Pair:
      if (i > 1) return false;
      *out = i == 0 ? car(v) : cdr(v);
      return true;
    case Type::Vector:
      if (i >= vector_length(v)) return false;
      *out = vector_data(v)[i];
      return true;
    case Type::Box:
      if (i > 0) return false;
      *out = box_value(v);
      return true;
    case Type::Struct:
      if (is_racket_set(v)) {  // its parts are its elements
        Value table = racket_set_table(v);
        if (hc.table != table.as_object()) {
          hc.table = table.as_object();
          hc.entries.clear();
          hash_entries(table, hc.entries, HashOrder::Table);
        }
        if (i >= hc.entries.size()) return false;
        *out = hc.entries[i].first;
        return true;
      }
      if (i >= struct_nfields(v)) return false;
      *out = struct_fields(v)[i];
      return true;
    case Type::HashTable: {
      if (hc.table != v.as_object()) {
        hc.table = v.as_object();
        hc.entries.clear();
        hash_entries(v, hc.entries, HashOrder::Table);
      }
      uint32_t entry = i / 2;
      if (entry >= hc.entries.size()) return false;
      // value first, then key
      *out = i % 2 == 0 ? hc.entries[entry].second : hc.entries[entry].first;
      return true;
    }
    default:
      return false;
  }
}

size_t address_hash(const Object* o) {
  uint64_t x = reinterpret_cast<uintptr_t>(o) >> 3;
  x ^= x >> 29;
  x *= 0xbf58476d1ce4e5b9ull;
  return size_t(x ^ (x >> 32));
}

}  // namespace

PrintGraph::PrintGraph(Interp& I, Value root, bool quoting, bool show_sharing)
    : quoting_(quoting), show_sharing_(show_sharing) {
  if (!print_is_compound(root)) return;
  if (!show_sharing && analyse_acyclic(I, root)) return;
  slots_.clear();
  used_ = 0;
  analyse(I, root);
}

const PrintGraph::Slot* PrintGraph::lookup(const Object* o) const {
  if (slots_.empty()) return nullptr;
  size_t mask = slots_.size() - 1;
  for (size_t i = address_hash(o) & mask;; i = (i + 1) & mask) {
    const Slot& s = slots_[i];
    if (s.key == o) return &s;
    if (!s.key) return nullptr;
  }
}

PrintGraph::Slot& PrintGraph::slot(const Object* o, bool* fresh) {
  if ((used_ + 1) * 2 > slots_.size()) {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.empty() ? 64 : old.size() * 2, Slot{});
    size_t mask = slots_.size() - 1;
    for (const Slot& s : old) {
      if (!s.key) continue;
      size_t i = address_hash(s.key) & mask;
      while (slots_[i].key) i = (i + 1) & mask;
      slots_[i] = s;
    }
  }
  size_t mask = slots_.size() - 1;
  size_t i = address_hash(o) & mask;
  for (;; i = (i + 1) & mask) {
    if (slots_[i].key == o) {
      *fresh = false;
      return slots_[i];
    }
    if (!slots_[i].key) break;
  }
  *fresh = true;
  ++used_;
  slots_[i].key = o;
  return slots_[i];
}

bool PrintGraph::meet(Value v, RootedValues& stack, std::vector<uint32_t>& cursors, std::vector<uint8_t>& esc) {
  if (!print_is_compound(v)) return false;
  if (is_hash(v) && hash_count(v) == 0 && !hash_info(v)->is_mutable) return false;
  bool fresh;
  Slot& s = slot(v.as_object(), &fresh);
  if (fresh) {
    s.state = kInProgress;
    stack.push_back(v);
    cursors.push_back(0);
    esc.push_back(0);
    return false;
  }
  // Met again: through a cycle (still in progress) or shared.
  State g = s.state;
  bool was_mark_escaping = g == kMarked && s.mark_escapes;
  if (g == kInProgress) found_cycle_ = true;
  if (g != kMarked) {
    s.state = kMarked;
    s.mark_escapes = g == kDoneEscapes;
    s.label = int32_t(labels_.size());
    labels_.push_back(Label{});
  }
  return g == kDoneEscapes || was_mark_escaping;
}

// The quick pass, for values without cycles (the usual case). It walks the
// same order as Racket's but keeps in the table only the compounds that
// contain compounds or need constructor notation: a compound whose parts are
// all atoms cannot lie on a cycle other than one through its own cdrs, which
// the walk of a list's cdr chain detects (tortoise and hare). It returns
// false, leaving the table incomplete, as soon as it finds any cycle.
bool PrintGraph::analyse_acyclic(Interp& I, Value root) {
  HashChildren hash_children;
  struct Node {
    uint32_t index = 0;     // next part (non-pairs)
    uint32_t steps = 0;     // pairs: cdrs followed
    bool escapes = false;   // some part needs constructor notation
    bool tabled = false;
    bool tail_done = false;  // pairs: the non-null final cdr was visited
  };
  RootedValues values(I.heap);  // per node: the compound, the list cursor, the tortoise
  std::vector<Node> nodes;
  constexpr int kCycle = -1;
  // A part met on the walk: 1 when it is known to need constructor
  // notation, kCycle at a cycle, 0 otherwise (new compounds are pushed).
  auto meet_part = [&](Value c) -> int {
    if (is_hash(c) && hash_count(c) == 0 && !hash_info(c)->is_mutable) return 0;
    if (const Slot* s = lookup(c.as_object())) {
      if (s->state == kInProgress) return kCycle;
      return s->state == kDoneEscapes ? 1 : 0;
    }
    values.push_back(c);
    values.push_back(c);
    values.push_back(c);
    nodes.push_back(Node{});
    return 0;
  };
  meet_part(root);
  while (!nodes.empty()) {
    size_t at = nodes.size() - 1;
    size_t base = 3 * at;
    Value v = values[base];
    Value part;
    bool have = false;
    if (is_pair(v)) {
      Value cursor = values[base + 1];
      if (is_pair(cursor)) {
        part = car(cursor);
        have = true;
        Value next = cdr(cursor);
        values[base + 1] = next;
        if (++nodes[at].steps % 2 == 0) values[base + 2] = cdr(values[base + 2]);
        if (is_pair(next) && next == values[base + 2]) return false;  // the cdrs loop
      } else if (!cursor.is_null() && !nodes[at].tail_done) {
        nodes[at].tail_done = true;
        part = cursor;
        have = true;
      }
    } else {
      have = child_of(v, nodes[at].index++, &part, hash_children);
    }
    if (have) {
      if (!print_is_compound(part)) continue;
      if (!nodes[at].tabled) {
        bool fresh;
        slot(v.as_object(), &fresh).state = kInProgress;
        nodes[at].tabled = true;
      }
      int r = meet_part(part);
      if (r == kCycle) return false;
      if (r == 1) nodes[at].escapes = true;
      continue;
    }
    bool result;
    if (is_type(v, Type::Struct) && !struct_type_info(struct_type_of(v))->prefab) result = quoting_;
    else result = nodes[at].escapes && quoting_;
    if (nodes[at].tabled || result) {
      bool fresh;
      Slot& s = slot(v.as_object(), &fresh);
      s.state = result ? kDoneEscapes : kDone;
      s.escapes = result;
    }
    nodes.pop_back();
    for (int i = 0; i < 3; ++i) values.pop_back();
    if (result && !nodes.empty()) nodes.back().escapes = true;
  }
  return true;
}

// The full pass, as Racket makes it: every compound is in the table, and
// every one met twice gets a label.
void PrintGraph::analyse(Interp& I, Value root) {
  HashChildren hash_children;
  RootedValues stack(I.heap);
  std::vector<uint32_t> cursors;
  std::vector<uint8_t> esc;
  meet(root, stack, cursors, esc);
  while (!stack.empty()) {
    Value v = stack.back();
    Value c;
    if (child_of(v, cursors.back()++, &c, hash_children)) {
      if (c.is_empty_slot()) continue;
      size_t depth = stack.size();
      if (meet(c, stack, cursors, esc)) esc[depth - 1] = 1;
      continue;
    }
    // All parts visited: does v need constructor notation?
    bool parts_escape = esc.back() != 0;
    bool result;
    if (is_type(v, Type::Struct) && !struct_type_info(struct_type_of(v))->prefab) result = quoting_;
    else result = parts_escape && quoting_;
    stack.pop_back();
    cursors.pop_back();
    esc.pop_back();
    bool fresh;
    Slot& s = slot(v.as_object(), &fresh);
    if (s.state == kInProgress) s.state = result ? kDoneEscapes : kDone;
    if (result) s.escapes = true;
    if (result && !esc.empty()) esc.back() = 1;
  }
  labels_active_ = (found_cycle_ || show_sharing_) && !labels_.empty();
}

bool PrintGraph::needs_constructor(Value v) const {
  if (!v.is_object()) return false;
  const Slot* s = lookup(v.as_object());
  return s && s->escapes;
}

int PrintGraph::label_of(Value v) const {
  if (!labels_active_ || !v.is_object()) return -1;
  const Slot* s = lookup(v.as_object());
  return s ? s->label : -1;
}

int PrintGraph::define_label(int label, bool by_discovery) {
  Label& l = labels_[size_t(label)];
  l.number = by_discovery ? label : next_number_++;
  definition_log_.push_back(label);
  return l.number;
}

void PrintGraph::rollback(Checkpoint c) {
  while (definition_log_.size() > c.log_size) {
    labels_[size_t(definition_log_.back())].number = -1;
    definition_log_.pop_back();
  }
  next_number_ = c.next_number;
}

}  // namespace ergo
