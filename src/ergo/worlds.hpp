// worlds.hpp — interned world states and belief states, with cached action facts, for the FSA planners.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/interp.hpp"

namespace ergo {

class ErgoState;

// A map from 64-bit keys (all but ~0) to int32 values, by open addressing
// with linear probing, kept at most half full.
class KeyMap {
 public:
  // The value of key, or nullptr.
  const int32_t* find(uint64_t key) const {
    if (slots_.empty()) return nullptr;
    for (size_t j = home(key);; j = (j + 1) & mask_) {
      if (slots_[j].key == key) return &slots_[j].val;
      if (slots_[j].key == kEmpty) return nullptr;
    }
  }
  // The value of key, made `fresh` if missing. The reference stays valid
  // until the next call of slot().
  int32_t& slot(uint64_t key, int32_t fresh);
  size_t size() const { return count_; }

 private:
  static constexpr uint64_t kEmpty = ~uint64_t(0);
  struct Slot {
    uint64_t key = kEmpty;
    int32_t val = 0;
  };
  size_t home(uint64_t key) const {
    uint64_t x = key * 0x9e3779b97f4a7c15ULL;
    return size_t(x ^ (x >> 29) ^ (x >> 47)) & mask_;
  }
  std::vector<Slot> slots_;
  size_t mask_ = 0, count_ = 0;
};

// The planners of Chapter 12 search over belief states: ordered lists of
// possible world states. A WorldTable gives every distinct world state (a row
// of fluent values, compared with equal?) a small integer, and every distinct
// belief state (a sequence of world numbers, compared element by element, so
// order matters as it does for the equal? of the book's lists of states) a
// small integer too. What the search asks of a world or a belief is computed
// once and cached:
//
//   * world w and action a: the prerequisite, the sensing result, the world
//     after the effects;
//   * belief b and action a: whether the prerequisite is known (true in every
//     world, evaluated in order until one is false), and the partition of the
//     worlds after a by sensing result;
//   * world w and belief b: whether the goal holds / is known.
//
// Caching is sound because prerequisites, sensing results and effects are
// functions of the fluent values and the action. A table lives for one call
// of a planner.
//
// Evaluation loads a world into the fluent cells (without the trail) and
// calls the action's procedures; the caller restores the fluents afterwards.
class WorldTable {
 public:
  struct Group {
    int32_t r;  // sensing result (see result())
    int32_t b;  // the belief state of the worlds giving it, after the action
  };
  // How the groups of a partition are ordered: by decreasing number of
  // worlds (the least constrained first), or increasing; equal sizes keep
  // the order in which their results first appear.
  enum class Order { Loose, Tight };

  // belief_legal: whether legal() remembers its answer per belief (worth it
  // when the same belief is asked about the same action again and again)
  WorldTable(Interp& I, Order order, bool belief_legal = true);
  WorldTable(const WorldTable&) = delete;
  WorldTable& operator=(const WorldTable&) = delete;

  // --- worlds ---
  size_t width() const { return width_; }
  int32_t intern_row(const Value* row);  // width() values, fluent definition order
  int32_t intern_cells();                // the current values of the fluent cells
  const Value* row(int32_t w) const { return &rows_[size_t(w) * width_]; }
  void load(int32_t w);                  // world w into the fluent cells
  void forget_loaded() { loaded_ = -1; }

  // --- actions (interned with equal?) ---
  int32_t intern_action(Value a);
  Value action(int32_t a) const { return actions_[size_t(a)]; }

  // --- sensing results (interned with eq?) ---
  Value result(int32_t r) const { return results_[size_t(r)]; }

  // --- beliefs ---
  int32_t intern_belief(const int32_t* ws, size_t n);
  size_t belief_size(int32_t b) const { return size_t(bstart_[size_t(b) + 1] - bstart_[size_t(b)]); }
  const int32_t* belief(int32_t b) const { return &bworlds_[size_t(bstart_[size_t(b)])]; }
  size_t belief_count() const { return bstart_.size() - 1; }

  // known? of the goal (a thunk) in every world of b
  bool goal_known(int32_t b, Value goal);
  // legal-action? in every world of b
  bool legal(int32_t b, int32_t a);
  // The partition of b after a (a must be legal in b), as an offset for
  // groups(): stable for the life of the table.
  int32_t partition(int32_t b, int32_t a);
  int32_t group_count(int32_t off) const { return groups_[size_t(off)]; }
  Group group(int32_t off, int32_t i) const {
    return Group{groups_[size_t(off) + 1 + 2 * size_t(i)], groups_[size_t(off) + 2 + 2 * size_t(i)]};
  }

  uint64_t world_count() const { return rows_.size() / (width_ ? width_ : 1); }

 private:
  struct WorldAct {
    int8_t pre = -1;      // prerequisite: -1 unknown, 0 false, 1 true
    int32_t r = -1;       // sensing result, -1 until the effects are known
    int32_t next = -1;    // the world after the action
  };
  WorldAct& world_act(int32_t w, int32_t a);
  bool world_legal(int32_t w, int32_t a);
  void world_effects(int32_t w, int32_t a);
  int32_t intern_result(Value r);
  // The entry of (belief, action) in bact_, made (as -2) if missing.
  int32_t& bact(int32_t b, int32_t a) { return bact_.slot(uint64_t(uint32_t(b)) << 32 | uint32_t(a), -2); }

  Interp& I;
  ErgoState& E;
  Order order_;
  bool belief_legal_;
  size_t width_;
  int32_t loaded_ = -1;  // the world the fluent cells hold, or -1

  AppendOnlyRoots rows_roots_;  // keeps the values of rows_ alive
  std::vector<Value> rows_;
  std::unordered_multimap<uint64_t, int32_t> row_index_;

  AppendOnlyRoots actions_roots_;  // keeps actions_ alive
  std::vector<Value> actions_;
  KeyMap action_index_;               // hash -> the latest action with it
  std::vector<int32_t> action_chain_;  // action -> an earlier one with its hash, or -1
  std::vector<std::vector<WorldAct>> world_acts_;  // per action, per world
  std::vector<int8_t> world_goal_;                 // -1 unknown

  AppendOnlyRoots results_roots_;
  std::vector<Value> results_;
  std::unordered_map<uint64_t, int32_t> result_index_;

  std::vector<int32_t> bworlds_;
  std::vector<int32_t> bstart_;  // belief b is bworlds_[bstart_[b] .. bstart_[b+1])
  std::unordered_multimap<uint64_t, int32_t> belief_index_;
  std::vector<int8_t> belief_goal_;
  // Per (belief, action), an open-addressing table keyed by b << 32 | a:
  // -2 not computed, -1 not legal, -3 legal with the partition not
  // computed, else the offset in groups_ of [count, then count Groups].
  KeyMap bact_;
  // actions by identity, before equal?: a direct-mapped cache whose slots
  // keep their objects alive (seen_objects_), so that no other object can
  // take a cached address; objects that leave it may be collected (a
  // program that builds its actions afresh keeps only the first of each)
  static constexpr size_t kSeenSlots = 1024;
  KeyMap representative_;  // actions_ by identity (they live as long as the table)
  RootedValues seen_objects_;
  std::vector<int32_t> seen_ids_ = std::vector<int32_t>(kSeenSlots, -1);
  std::vector<int32_t> groups_;

  // scratch for partitions
  std::vector<int32_t> scratch_r_, scratch_w_, order_idx_, scratch_rs_, scratch_gb_, scratch_gs_, scratch_ws_;
};

}  // namespace ergo
