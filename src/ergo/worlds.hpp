// worlds.hpp — interned world states and belief states, with cached action facts, for the FSA planners.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/interp.hpp"

namespace ergo {

class ErgoState;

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

  WorldTable(Interp& I, Order order);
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
  void grow_action_stride();

  Interp& I;
  ErgoState& E;
  Order order_;
  size_t width_;
  int32_t loaded_ = -1;  // the world the fluent cells hold, or -1

  AppendOnlyRoots rows_roots_;  // keeps the values of rows_ alive
  std::vector<Value> rows_;
  std::unordered_multimap<uint64_t, int32_t> row_index_;

  AppendOnlyRoots actions_roots_;
  std::vector<Value> actions_;
  std::unordered_multimap<uint64_t, int32_t> action_index_;
  std::vector<std::vector<WorldAct>> world_acts_;  // per action, per world
  std::vector<int8_t> world_goal_;                 // -1 unknown

  AppendOnlyRoots results_roots_;
  std::vector<Value> results_;
  std::unordered_map<uint64_t, int32_t> result_index_;

  std::vector<int32_t> bworlds_;
  std::vector<int32_t> bstart_;  // belief b is bworlds_[bstart_[b] .. bstart_[b+1])
  std::unordered_multimap<uint64_t, int32_t> belief_index_;
  std::vector<int8_t> belief_goal_;
  // Per belief and action (stride astride_): -2 not computed, -1 not legal,
  // -3 legal with the partition not computed, else the offset in groups_ of
  // [count, then count Groups].
  size_t astride_ = 8;
  std::vector<int32_t> bact_;
  std::vector<int32_t> groups_;

  // scratch for partitions
  std::vector<int32_t> scratch_r_, scratch_w_, order_idx_;
};

}  // namespace ergo
