// states.cpp — state sets and their columns: construction, selection, loading into fluent cells, grouping.
#include "ergo/states.hpp"

#include <algorithm>
#include <cstring>
#include <unordered_map>

#include "ergo/bat.hpp"
#include "data/equal.hpp"
#include "data/numbers.hpp"

namespace ergo {

namespace states {

// Column layout (kTypeStateColumn, see states.hpp):
//   vals  kConst: [v]; kCodes: the code table; kValues: the rows; kDoubles: none
//   raw   uint64 kind, uint64 rows, then kDoubles: rows doubles, kCodes: rows bytes
// StateSet layout (kTypeStateSet): vals = columns, raw = uint64 count.
namespace {

constexpr size_t kColumnHeader = 16;

struct ColumnRaw {
  uint64_t kind;
  uint64_t rows;
};

ColumnRaw* column_raw(Value c) { return reinterpret_cast<ColumnRaw*>(as_generic(c)->raw()); }
double* column_doubles(Value c) { return reinterpret_cast<double*>(as_generic(c)->raw() + kColumnHeader); }
uint8_t* column_codes(Value c) { return as_generic(c)->raw() + kColumnHeader; }

Generic* new_column(Interp& I, ColumnKind kind, size_t rows, uint32_t nvals, size_t data_bytes) {
  if (data_bytes > (size_t(1) << 31) || nvals > (uint32_t(1) << 30))
    throw_exn(I, ExnKind::Fail, "define-states: too many states");
  Generic* g = I.heap.make_generic(kTypeStateColumn, nvals, uint32_t(kColumnHeader + data_bytes));
  auto* r = reinterpret_cast<ColumnRaw*>(g->raw());
  r->kind = uint64_t(kind);
  r->rows = rows;
  return g;
}

bool same_value(Value a, Value b) {
  if (a.bits() == b.bits()) return true;
  if (is_flonum(a) && is_flonum(b)) {
    double x = flonum_value(a), y = flonum_value(b);
    return std::memcmp(&x, &y, sizeof x) == 0;
  }
  return false;
}

}  // namespace

Value make_set(Interp& I, const Value* columns, size_t w, size_t n) {
  Generic* g = I.heap.make_generic(kTypeStateSet, uint32_t(w), 8);
  for (size_t k = 0; k < w; ++k) g->vals[k] = columns[k];
  uint64_t n64 = n;
  std::memcpy(g->raw(), &n64, 8);
  return Value::object(g);
}

Value with_column(Interp& I, Value set, size_t k, Value col) {
  size_t w = width(set);
  Value out = make_set(I, as_generic(set)->vals, w, count(set));
  as_generic(out)->vals[k] = col;  // out is the newest object: no barrier needed
  return out;
}

Value widen(Interp& I, Value set, size_t w) {
  size_t old = width(set);
  if (w <= old) return set;
  ErgoState& E = ergo_state(I);
  RootedValues cols(I.heap);
  for (size_t k = 0; k < old; ++k) cols.push_back(column(set, k));
  for (size_t k = old; k < w; ++k) cols.push_back(make_const_column(I, cell_value(E.fluents[k])));
  return make_set(I, cols.vec().data(), w, count(set));
}

ColumnKind kind(Value c) { return ColumnKind(column_raw(c)->kind); }
size_t column_count(Value c) { return size_t(column_raw(c)->rows); }

const void* column_data(Value c) {
  switch (kind(c)) {
    case ColumnKind::kDoubles: return column_doubles(c);
    case ColumnKind::kCodes: return column_codes(c);
    default: return as_generic(c)->vals;
  }
}

Value column_value(Interp& I, Value c, size_t i) {
  switch (kind(c)) {
    case ColumnKind::kConst: return as_generic(c)->vals[0];
    case ColumnKind::kDoubles: return I.heap.flonum(column_doubles(c)[i]);
    case ColumnKind::kCodes: return as_generic(c)->vals[column_codes(c)[i]];
    case ColumnKind::kValues: return as_generic(c)->vals[i];
  }
  return kFalse;
}

Value make_const_column(Interp& I, Value v) {
  Generic* g = new_column(I, ColumnKind::kConst, 1, 1, 0);
  g->vals[0] = v;
  return Value::object(g);
}

Value column_from_values(Interp& I, const Value* vals, size_t n) {
  ColumnBuilder b(I);
  for (size_t i = 0; i < n; ++i) b.put(vals[i]);
  return b.finish();
}

Value select_column(Interp& I, Value c, const uint32_t* idx, size_t n) {
  switch (kind(c)) {
    case ColumnKind::kConst: return c;
    case ColumnKind::kDoubles: {
      // all equal: a constant
      const double* d = column_doubles(c);
      bool same = true;
      for (size_t j = 1; j < n && same; ++j) same = std::memcmp(&d[idx[j]], &d[idx[0]], sizeof(double)) == 0;
      if (n > 0 && same) return make_const_column(I, I.heap.flonum(d[idx[0]]));
      Generic* g = new_column(I, ColumnKind::kDoubles, n, 0, n * sizeof(double));
      d = column_doubles(c);
      auto* out = reinterpret_cast<double*>(g->raw() + kColumnHeader);
      for (size_t j = 0; j < n; ++j) out[j] = d[idx[j]];
      return Value::object(g);
    }
    case ColumnKind::kCodes:
    case ColumnKind::kValues: {
      ColumnBuilder b(I);
      for (size_t j = 0; j < n; ++j) b.put(column_value(I, c, idx[j]));
      return b.finish();
    }
  }
  return c;
}

Value select(Interp& I, Value set, const uint32_t* idx, size_t n) {
  size_t w = width(set);
  RootedValues cols(I.heap);
  for (size_t k = 0; k < w; ++k) cols.push_back(select_column(I, column(set, k), idx, n));
  return make_set(I, cols.vec().data(), w, n);
}

Value set_value(Interp& I, Value set, size_t k, size_t i, Value v) {
  Value c = column(set, k);
  size_t n = count(set);
  ColumnBuilder b(I);
  for (size_t j = 0; j < n; ++j) b.put(j == i ? v : column_value(I, c, j));
  Value nc = b.finish();
  return with_column(I, set, k, nc);
}

Value value(Interp& I, Value set, size_t k, size_t i) {
  if (k >= width(set)) return cell_value(ergo_state(I).fluents[k]);
  return column_value(I, column(set, k), i);
}

double weight(Interp& I, Value set, size_t i) {
  ErgoState& E = ergo_state(I);
  size_t k = E.weight_index;
  if (k == SIZE_MAX) return 1.0;
  Value v;
  if (set.is_false() || k >= width(set)) {
    v = cell_value(E.fluents[k]);
  } else {
    Value c = column(set, k);
    switch (kind(c)) {
      case ColumnKind::kDoubles: return column_doubles(c)[i];
      case ColumnKind::kConst: v = as_generic(c)->vals[0]; break;
      case ColumnKind::kCodes: v = as_generic(c)->vals[column_codes(c)[i]]; break;
      default: v = as_generic(c)->vals[i]; break;
    }
  }
  if (v.is_fixnum()) return double(v.as_fixnum());
  if (is_flonum(v)) return flonum_value(v);
  if (!num::is_real(v)) throw_wrong_type(I, "weight", "real?", v);
  return num::to_double(v);
}

namespace {
inline void store_cell(Interp& I, Value cell, Value v) { I.heap.store(cell.as_object(), &cell_value(cell), v); }
}  // namespace

void load_constants(Interp& I, Value set) {
  ErgoState& E = ergo_state(I);
  size_t w = width(set);
  for (size_t k = 0; k < w; ++k) {
    Value c = column(set, k);
    if (kind(c) == ColumnKind::kConst) store_cell(I, E.fluents[k], as_generic(c)->vals[0]);
  }
}

void load_varying(Interp& I, Value set, size_t i) {
  ErgoState& E = ergo_state(I);
  size_t w = width(set);
  for (size_t k = 0; k < w; ++k) {
    Value c = as_generic(set)->vals[k];
    Value v;
    switch (kind(c)) {
      case ColumnKind::kConst: continue;
      case ColumnKind::kDoubles: {
        double d = column_doubles(c)[i];
        v = I.heap.flonum(d);
        c = as_generic(set)->vals[k];  // (no object moves, but keep the reload explicit)
        break;
      }
      case ColumnKind::kCodes: v = as_generic(c)->vals[column_codes(c)[i]]; break;
      case ColumnKind::kValues: v = as_generic(c)->vals[i]; break;
    }
    store_cell(I, E.fluents[k], v);
  }
}

void load(Interp& I, Value set, size_t i) {
  load_constants(I, set);
  load_varying(I, set, i);
}

namespace {

// Groups of equal? values, in order of first occurrence.
struct Grouper {
  Interp& I;
  RootedValues keys;
  std::vector<std::vector<uint32_t>> rows;
  std::unordered_multimap<uint64_t, size_t> index;
  explicit Grouper(Interp& i) : I(i), keys(i.heap) {}
  void add(Value v, uint32_t row) {
    uint64_t h = equal_hash(v);
    auto [lo, hi] = index.equal_range(h);
    for (auto it = lo; it != hi; ++it) {
      if (equal(I, keys[it->second], v)) {
        rows[it->second].push_back(row);
        return;
      }
    }
    index.emplace(h, keys.size());
    keys.push_back(v);
    rows.push_back({row});
  }
  void add_column(Value c) {
    size_t n = column_count(c);
    if (kind(c) == ColumnKind::kConst) {
      n = 0;
    }
    for (size_t i = 0; i < n; ++i) add(column_value(I, c, i), uint32_t(i));
  }
};

}  // namespace

Value partition(Interp& I, Value set, Value by) {
  size_t n = count(set);
  Grouper g(I);
  if (kind(by) == ColumnKind::kConst) {
    if (n == 0) return kNull;
    RootedValue keep(I.heap, I.heap.cons(as_generic(by)->vals[0], set));
    return I.heap.cons(keep.get(), kNull);
  }
  g.add_column(by);
  RootedValues pairs(I.heap);
  for (size_t j = 0; j < g.keys.size(); ++j) {
    Value sub = select(I, set, g.rows[j].data(), g.rows[j].size());
    pairs.push_back(I.heap.cons(g.keys[j], sub));
  }
  return I.list_from(pairs.vec().data(), pairs.size());
}

Value distinct_values(Interp& I, Value c) {
  if (kind(c) == ColumnKind::kConst) {
    if (column_count(c) == 0) return kNull;
    return I.heap.cons(as_generic(c)->vals[0], kNull);
  }
  Grouper g(I);
  g.add_column(c);
  return I.list_from(g.keys.vec().data(), g.keys.size());
}

}  // namespace states

// ---------------------------------------------------------------------------
// ColumnBuilder
// ---------------------------------------------------------------------------

using states::ColumnKind;

ColumnBuilder::ColumnBuilder(Interp& interp) : I(interp), first_(interp.heap), values_(interp.heap) {}

void ColumnBuilder::put(Value v) {
  switch (kind_) {
    case ColumnKind::kConst:
      if (n_ == 0) {
        first_.clear();
        first_.push_back(v);
        ++n_;
        return;
      }
      if (states::same_value(first_[0], v)) {
        ++n_;
        return;
      }
      if (is_flonum(first_[0]) && is_flonum(v)) {
        to_doubles();
      } else if (!is_flonum(first_[0]) && !is_flonum(v)) {
        to_codes();
      } else {
        to_values();
      }
      put(v);
      return;
    case ColumnKind::kDoubles:
      if (is_flonum(v)) {
        doubles_.push_back(flonum_value(v));
        ++n_;
        return;
      }
      to_values();
      put(v);
      return;
    case ColumnKind::kCodes: {
      if (!is_flonum(v)) {
        size_t m = first_.size();
        for (size_t j = 0; j < m; ++j) {
          if (first_[j].bits() == v.bits()) {
            codes_.push_back(uint8_t(j));
            ++n_;
            return;
          }
        }
        if (m < states::kMaxCodes) {
          first_.push_back(v);
          codes_.push_back(uint8_t(m));
          ++n_;
          return;
        }
      }
      to_values();
      put(v);
      return;
    }
    case ColumnKind::kValues:
      values_.push_back(v);
      ++n_;
      return;
  }
}

void ColumnBuilder::to_doubles() {
  doubles_.reserve(std::max(expect_, n_ + 1));
  doubles_.assign(n_, flonum_value(first_[0]));
  kind_ = ColumnKind::kDoubles;
}

void ColumnBuilder::to_codes() {
  codes_.reserve(std::max(expect_, n_ + 1));
  codes_.assign(n_, 0);
  kind_ = ColumnKind::kCodes;
}

void ColumnBuilder::to_values() {
  values_.reserve(std::max(expect_, n_ + 1));
  switch (kind_) {
    case ColumnKind::kConst:
      for (size_t i = 0; i < n_; ++i) values_.push_back(first_[0]);
      break;
    case ColumnKind::kDoubles:
      for (double d : doubles_) values_.push_back(I.heap.flonum(d));
      doubles_.clear();
      doubles_.shrink_to_fit();
      break;
    case ColumnKind::kCodes:
      for (uint8_t c : codes_) values_.push_back(first_[c]);
      codes_.clear();
      codes_.shrink_to_fit();
      break;
    case ColumnKind::kValues: break;
  }
  kind_ = ColumnKind::kValues;
}

Value ColumnBuilder::finish(bool reverse) {
  Value out;
  size_t n = n_;
  switch (kind_) {
    case ColumnKind::kConst: {
      Generic* g = states::new_column(I, ColumnKind::kConst, n, 1, 0);
      g->vals[0] = n == 0 ? kFalse : first_[0];
      out = Value::object(g);
      break;
    }
    case ColumnKind::kDoubles: {
      Generic* g = states::new_column(I, ColumnKind::kDoubles, n, 0, n * sizeof(double));
      auto* d = reinterpret_cast<double*>(g->raw() + states::kColumnHeader);
      if (reverse) {
        for (size_t i = 0; i < n; ++i) d[i] = doubles_[n - 1 - i];
      } else if (n) {  // an empty vector's data() may be null
        std::memcpy(d, doubles_.data(), n * sizeof(double));
      }
      out = Value::object(g);
      break;
    }
    case ColumnKind::kCodes: {
      size_t m = first_.size();
      Generic* g = states::new_column(I, ColumnKind::kCodes, n, uint32_t(m), n);
      for (size_t j = 0; j < m; ++j) g->vals[j] = first_[j];
      uint8_t* c = g->raw() + states::kColumnHeader;
      if (reverse) {
        for (size_t i = 0; i < n; ++i) c[i] = codes_[n - 1 - i];
      } else if (n) {
        std::memcpy(c, codes_.data(), n);
      }
      out = Value::object(g);
      break;
    }
    case ColumnKind::kValues: {
      Generic* g = states::new_column(I, ColumnKind::kValues, n, uint32_t(n), 0);
      const Value* src = values_.data();
      if (reverse) {
        for (size_t i = 0; i < n; ++i) g->vals[i] = src[n - 1 - i];
      } else {
        for (size_t i = 0; i < n; ++i) g->vals[i] = src[i];
      }
      out = Value::object(g);
      break;
    }
  }
  kind_ = ColumnKind::kConst;
  n_ = 0;
  expect_ = 0;
  first_.clear();
  doubles_.clear();
  doubles_.shrink_to_fit();
  codes_.clear();
  codes_.shrink_to_fit();
  values_.truncate(0);
  return out;
}

}  // namespace ergo
