// worlds.cpp — interned world and belief states for the FSA planners, and their cached action facts.
#include "ergo/worlds.hpp"

#include <algorithm>

#include "ergo/bat.hpp"
#include "data/equal.hpp"

namespace ergo {

namespace {
inline uint64_t mix(uint64_t h, uint64_t x) {
  h ^= x + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h;
}

// An action's parts are evaluated in one world at a time, the one in the
// fluent cells: the engine is in single-state mode meanwhile.
// Nothing of it is trailed: the cells are only a window on the world.
struct OneWorld {
  ErgoState& E;
  Value saved;
  bool trail_on;
  explicit OneWorld(ErgoState& e) : E(e), saved(e.states), trail_on(e.trail_on) {
    E.states = kFalse;
    E.trail_on = false;
  }
  ~OneWorld() {
    E.states = saved;
    E.trail_on = trail_on;
  }
};
}  // namespace

WorldTable::WorldTable(Interp& interp, Order order, bool belief_legal)
    : I(interp), E(ergo_state(interp)), order_(order), belief_legal_(belief_legal), width_(E.fluents.size()), rows_roots_(interp.heap),
      actions_roots_(interp.heap), results_roots_(interp.heap), seen_objects_(interp.heap) {
  seen_objects_.vec().assign(kSeenSlots, kFalse);
  bstart_.push_back(0);
}

// --- worlds ---------------------------------------------------------------------

namespace {
// A hash code consistent with equal? for fluent values and actions: a walk of the list
// structure without allocation, atoms by identity (symbols are interned,
// fixnums and characters immediate), flonums by eqv_hash, anything else by
// equal_hash.
uint64_t value_hash(Value a) {
  alignas(Value) unsigned char room[32 * sizeof(Value)];  // left uninitialized
  Value* stack = reinterpret_cast<Value*>(room);
  int top = 0;
  stack[top++] = a;
  uint64_t h = 0x51ed27;
  int budget = 256;
  while (top > 0 && budget-- > 0) {
    Value x = stack[--top];
    if (is_pair(x)) {
      h = mix(h, 0x0cabd122);
      if (top + 2 > 32) return mix(h, equal_hash(x));
      stack[top++] = cdr(x);
      stack[top++] = car(x);
    } else if (!x.is_object() || is_symbol(x)) {
      h = mix(h, x.bits());
    } else if (is_flonum(x)) {  // (such as the weight of a state)
      h = mix(h, eqv_hash(x));
    } else {
      h = mix(h, equal_hash(x));
    }
  }
  return h == ~uint64_t(0) ? 0 : h;
}
}  // namespace


int32_t WorldTable::intern_row(const Value* row) {
  uint64_t h = 0;
  for (size_t i = 0; i < width_; ++i) h = mix(h, value_hash(row[i]));
  auto range = row_index_.equal_range(h);
  for (auto it = range.first; it != range.second; ++it) {
    const Value* other = this->row(it->second);
    bool same = true;
    for (size_t i = 0; i < width_ && same; ++i) same = other[i] == row[i] || equal(I, other[i], row[i]);
    if (same) return it->second;
  }
  int32_t w = int32_t(world_count());
  for (size_t i = 0; i < width_; ++i) {
    rows_.push_back(row[i]);
    rows_roots_.push_back(row[i]);
  }
  row_index_.emplace(h, w);
  world_goal_.push_back(-1);
  return w;
}

int32_t WorldTable::intern_cells() {
  alignas(Value) unsigned char room[16 * sizeof(Value)];  // left uninitialized
  std::vector<Value> big;
  Value* row = reinterpret_cast<Value*>(room);
  if (width_ > 16) {
    big.resize(width_);
    row = big.data();
  }
  // (the values stay reachable from the fluent cells meanwhile)
  for (size_t i = 0; i < width_; ++i) row[i] = cell_value(E.fluents[i]);
  int32_t w = intern_row(row);
  loaded_ = w;
  return w;
}

void WorldTable::load(int32_t w) {
  if (loaded_ == w) return;
  const Value* r = row(w);
  for (size_t i = 0; i < width_; ++i) {
    Value cell = E.fluents[i];
    I.heap.store(cell.as_object(), &cell_value(cell), r[i]);
  }
  loaded_ = w;
}

// --- actions and results --------------------------------------------------------


int32_t WorldTable::intern_action(Value a) {
  size_t seen = (a.bits() >> 4) & (kSeenSlots - 1);
  if (seen_ids_[seen] >= 0 && seen_objects_[seen] == a) return seen_ids_[seen];
  int32_t id = -1;
  if (const int32_t* rep = representative_.find(a.bits())) {
    id = *rep;
  } else {
    uint64_t h = value_hash(a);
    const int32_t* head = action_index_.find(h);
    for (int32_t i = head ? *head : -1; i >= 0 && id < 0; i = action_chain_[size_t(i)])
      if (equal(I, actions_[size_t(i)], a)) id = i;
    if (id < 0) {
      id = int32_t(actions_.size());
      actions_.push_back(a);
      actions_roots_.push_back(a);
      action_chain_.push_back(head ? *head : -1);
      action_index_.slot(h, id) = id;
      representative_.slot(a.bits(), id);
      world_acts_.emplace_back();
    }
  }
  seen_objects_[seen] = a;
  seen_ids_[seen] = id;
  return id;
}

int32_t& KeyMap::slot(uint64_t key, int32_t fresh) {
  if (2 * (count_ + 1) > slots_.size()) {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.resize(std::max<size_t>(64, old.size() * 2));
    mask_ = slots_.size() - 1;
    for (const Slot& x : old) {
      if (x.key == kEmpty) continue;
      size_t j = home(x.key);
      while (slots_[j].key != kEmpty) j = (j + 1) & mask_;
      slots_[j] = x;
    }
  }
  size_t j = home(key);
  while (slots_[j].key != key) {
    if (slots_[j].key == kEmpty) {
      slots_[j].key = key;
      slots_[j].val = fresh;
      ++count_;
      break;
    }
    j = (j + 1) & mask_;
  }
  return slots_[j].val;
}

int32_t WorldTable::intern_result(Value r) {
  auto it = result_index_.find(r.bits());
  if (it != result_index_.end()) return it->second;
  int32_t id = int32_t(results_.size());
  results_.push_back(r);
  results_roots_.push_back(r);
  result_index_.emplace(r.bits(), id);
  return id;
}

WorldTable::WorldAct& WorldTable::world_act(int32_t w, int32_t a) {
  auto& v = world_acts_[size_t(a)];
  if (v.size() <= size_t(w)) v.resize(std::max(size_t(w) + 1, v.size() * 2));
  return v[size_t(w)];
}

bool WorldTable::world_legal(int32_t w, int32_t a) {
  WorldAct& wa = world_act(w, a);
  if (wa.pre < 0) {
    load(w);
    OneWorld one(E);
    bool ok = E.legal(action(a)).is_true();
    world_act(w, a).pre = ok ? 1 : 0;
    return ok;
  }
  return wa.pre == 1;
}

void WorldTable::world_effects(int32_t w, int32_t a) {
  if (world_act(w, a).r >= 0) return;
  load(w);
  OneWorld one(E);
  Value act = action(a);
  Value def = E.action_definition(act);
  bool senses = !def.is_false() && !as_generic(def)->vals[kActSensing].is_false();
  int32_t r = intern_result(senses ? E.sensing_value(act) : kTrue);
  E.change_state(act);
  int32_t next = intern_cells();
  WorldAct& wa = world_act(w, a);
  wa.r = r;
  wa.next = next;
}

// --- beliefs --------------------------------------------------------------------

int32_t WorldTable::intern_belief(const int32_t* ws, size_t n) {
  uint64_t h = n;
  for (size_t i = 0; i < n; ++i) h = mix(h, uint64_t(ws[i]));
  auto range = belief_index_.equal_range(h);
  for (auto it = range.first; it != range.second; ++it) {
    int32_t b = it->second;
    if (belief_size(b) == n && std::equal(ws, ws + n, belief(b))) return b;
  }
  int32_t b = int32_t(belief_count());
  bworlds_.insert(bworlds_.end(), ws, ws + n);
  bstart_.push_back(int32_t(bworlds_.size()));
  belief_index_.emplace(h, b);
  belief_goal_.push_back(-1);
  return b;
}

bool WorldTable::goal_known(int32_t b, Value goal) {
  int8_t& known = belief_goal_[size_t(b)];
  if (known >= 0) return known == 1;
  bool all = true;
  size_t n = belief_size(b);
  for (size_t i = 0; i < n && all; ++i) {
    int32_t w = belief(b)[i];
    if (world_goal_[size_t(w)] < 0) {
      load(w);
      world_goal_[size_t(w)] = I.call0(goal).is_true() ? 1 : 0;
    }
    all = world_goal_[size_t(w)] == 1;
  }
  belief_goal_[size_t(b)] = all ? 1 : 0;
  return all;
}

bool WorldTable::legal(int32_t b, int32_t a) {
  if (!belief_legal_) {
    size_t n = belief_size(b);
    for (size_t i = 0; i < n; ++i)
      if (!world_legal(belief(b)[i], a)) return false;
    return true;
  }
  int32_t e = bact(b, a);
  if (e != -2) return e != -1;
  bool all = true;
  size_t n = belief_size(b);
  for (size_t i = 0; i < n && all; ++i) all = world_legal(belief(b)[i], a);
  bact(b, a) = all ? -3 : -1;
  return all;
}

int32_t WorldTable::partition(int32_t b, int32_t a) {
  int32_t e = bact(b, a);
  if (e >= 0) return e;
  size_t n = belief_size(b);
  Value def = E.action_definition(action(a));
  bool senses = !def.is_false() && !as_generic(def)->vals[kActSensing].is_false();
  // sensing result and next world of each world, in order
  scratch_r_.clear();
  scratch_w_.clear();
  for (size_t i = 0; i < n; ++i) {
    int32_t w = belief(b)[i];
    world_effects(w, a);
    const WorldAct& wa = world_act(w, a);
    scratch_r_.push_back(wa.r);
    scratch_w_.push_back(wa.next);
  }
  // the distinct results in order of first appearance
  std::vector<int32_t>& rs = scratch_rs_;
  rs.clear();
  for (int32_t r : scratch_r_)
    if (std::find(rs.begin(), rs.end(), r) == rs.end()) rs.push_back(r);
  // each group's worlds: in order without sensing; with sensing the book's
  // implementation conses each world onto its group, so they come reversed
  std::vector<int32_t>& gbelief = scratch_gb_;
  std::vector<int32_t>& gsize = scratch_gs_;
  std::vector<int32_t>& ws = scratch_ws_;
  gbelief.resize(rs.size());
  gsize.resize(rs.size());
  for (size_t g = 0; g < rs.size(); ++g) {
    ws.clear();
    if (senses) {
      for (size_t i = n; i-- > 0;)
        if (scratch_r_[i] == rs[g]) ws.push_back(scratch_w_[i]);
    } else {
      for (size_t i = 0; i < n; ++i)
        if (scratch_r_[i] == rs[g]) ws.push_back(scratch_w_[i]);
    }
    gbelief[g] = intern_belief(ws.data(), ws.size());
    gsize[g] = int32_t(ws.size());
  }
  order_idx_.resize(rs.size());
  for (size_t g = 0; g < rs.size(); ++g) order_idx_[g] = int32_t(g);
  if (order_ == Order::Loose) {
    std::stable_sort(order_idx_.begin(), order_idx_.end(), [&](int32_t x, int32_t y) { return gsize[x] > gsize[y]; });
  } else {
    std::stable_sort(order_idx_.begin(), order_idx_.end(), [&](int32_t x, int32_t y) { return gsize[x] < gsize[y]; });
  }
  int32_t off = int32_t(groups_.size());
  groups_.push_back(int32_t(rs.size()));
  for (int32_t g : order_idx_) {
    groups_.push_back(rs[size_t(g)]);
    groups_.push_back(gbelief[size_t(g)]);
  }
  bact(b, a) = off;
  return off;
}

}  // namespace ergo
