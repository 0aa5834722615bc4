// sequences.cpp — sequence objects (in-range, in-list, ...) and the runtime helpers of the `for` expansions.
#include "runtime/sequences.hpp"
#include "runtime/list_copy.hpp"

#include <cmath>

#include "print/printer.hpp"
#include "data/hash.hpp"
#include "data/numbers.hpp"
#include "data/structs.hpp"

namespace ergo {

namespace {

// The tag every sequence object carries in NativeSlot::ptr.
const char kSequenceTag = 0;

enum class SeqKind : int {
  List,      // a: the list
  Range,     // a: start, b: end, c: step (all real)
  Naturals,  // a: start (exact nonnegative integer)
  Vector,    // a: vector, b: first index, c: step, d: element count
  String,    // a: string, b: first index, c: step, d: element count
  Hash,      // a: hash table, b: HashMode
  Indexed,   // a: the underlying sequence (elements paired with 0, 1, ...)
  Value,     // a: the one element
  Cycle,     // a: vector of the elements repeated forever, b: their count
  Parallel,  // a: list of the sequences iterated in lockstep
};

enum HashMode : int { kHashBoth = 0, kHashKeys = 1, kHashValues = 2, kHashPairs = 3 };

constexpr uint32_t kSeqVals = 5;  // kind, a, b, c, d

Value make_sequence(Interp& I, SeqKind kind, bool stream, Value a, Value b = kFalse, Value c = kFalse,
                    Value d = kFalse) {
  Value s = I.make_native(const_cast<char*>(&kSequenceTag), nullptr, stream ? "stream" : "sequence", kSeqVals);
  Value* v = as_generic(s)->vals;
  v[0] = Value::fixnum(int(kind));
  v[1] = a;
  v[2] = b;
  v[3] = c;
  v[4] = d;
  return s;
}

SeqKind seq_kind(Value s) { return SeqKind(as_generic(s)->vals[0].as_fixnum()); }
Value seq_field(Value s, int i) { return as_generic(s)->vals[i]; }

// A proper list? (tortoise and hare: a cycle is not a list)
bool is_proper_list(Value v) {
  Value slow = v;
  for (;;) {
    if (v.is_null()) return true;
    if (!is_pair(v)) return false;
    v = cdr(v);
    if (v.is_null()) return true;
    if (!is_pair(v)) return false;
    v = cdr(v);
    slow = cdr(slow);
    if (v == slow) return false;
  }
}

[[noreturn]] void not_a_sequence(Interp& I, Value v, const std::string& who) {
  throw_exn(I, ExnKind::Contract,
            "for: expected a sequence for " + who + ", got something else: " +
                print_to_string(I, v, PrintStyle::Print));
}

[[noreturn]] void result_arity(Interp& I, int expected, int received) {
  throw_exn(I, ExnKind::Arity,
            "result arity mismatch;\n expected number of values not received\n  expected: " +
                std::to_string(expected) + "\n  received: " + std::to_string(received));
}

Value positive_infinity(Interp& I) { return I.heap.flonum(INFINITY); }

// Number of elements of (in-range start end step) with exact start and step:
// the count of i >= 0 with start + i*step < end (> end when step < 0), or
// +inf.0. Inexact ranges are materialised instead (see range_normal_form).
Value exact_range_count(Interp& I, Value start, Value end, Value step) {
  int dir = num::sign(I, step, "in-range");
  if (is_flonum(end)) {
    double e = flonum_value(end);
    if (std::isnan(e)) return Value::fixnum(0);
    if (std::isinf(e)) {
      if (dir == 0) return (e > 0) ? positive_infinity(I) : Value::fixnum(0);
      return ((e > 0) == (dir > 0)) ? positive_infinity(I) : Value::fixnum(0);
    }
    end = num::inexact_to_exact(I, end);
  }
  if (dir == 0) return num::compare(I, start, end, "in-range") < 0 ? positive_infinity(I) : Value::fixnum(0);
  Value q = num::div(I, num::sub(I, end, start), step);
  if (num::sign(I, q, "in-range") <= 0) return Value::fixnum(0);
  if (num::is_exact_integer(q)) return q;
  // a positive ratnum: its floor plus one
  Value numer = as_generic(q)->vals[0], denom = as_generic(q)->vals[1];
  return num::add(I, num::quotient(I, numer, denom), Value::fixnum(1));
}

bool range_is_exact(Value s) { return num::is_exact(seq_field(s, 1)) && num::is_exact(seq_field(s, 3)); }

// Elements of an inexact range by repeated addition, as Racket computes
// them, when the range is finite; otherwise the range itself.
Value range_normal_form(Interp& I, Value s) {
  Value start = seq_field(s, 1), end = seq_field(s, 2), step = seq_field(s, 3);
  if (range_is_exact(s)) {
    if (start == Value::fixnum(0) && step == Value::fixnum(1)) {
      Value n = exact_range_count(I, start, end, step);
      if (n.is_fixnum()) return n;
    }
    return s;
  }
  int dir = num::sign(I, step, "in-range");
  double e = num::to_double(end);
  if (dir == 0 || (std::isinf(e) && (e > 0) == (dir > 0))) return s;
  RootedValues items(I.heap);
  Value x = start;
  while (num::compare(I, x, end, "in-range") == (dir > 0 ? -1 : 1)) {
    items.push_back(x);
    x = num::add(I, x, step);
  }
  Value v = I.make_vector(items.size(), kFalse);
  for (size_t i = 0; i < items.size(); ++i) vector_data(v)[i] = items[i];
  return v;
}

// The element count of an indexed normal form (see sequences.hpp).
Value indexed_limit(Interp& I, Value s) {
  if (s.is_fixnum()) return s;
  if (is_vector(s)) return Value::fixnum(int64_t(vector_length(s)));
  if (is_string(s)) return Value::fixnum(int64_t(string_length(s)));
  if (is_sequence_object(s)) {
    switch (seq_kind(s)) {
      case SeqKind::Range:
        if (range_is_exact(s)) return exact_range_count(I, seq_field(s, 1), seq_field(s, 2), seq_field(s, 3));
        return positive_infinity(I);
      case SeqKind::Naturals: return positive_infinity(I);
      case SeqKind::Cycle: return seq_field(s, 2) == Value::fixnum(0) ? Value::fixnum(0) : positive_infinity(I);
      case SeqKind::Vector:
      case SeqKind::String: return seq_field(s, 4);
      default: break;
    }
  }
  return s;  // a nonnegative bignum count
}

Value indexed_ref(Interp& I, Value s, Value i) {
  if (is_vector(s)) return vector_data(s)[i.as_fixnum()];
  if (is_string(s)) return Value::character(string_data(s)[i.as_fixnum()]);
  if (is_sequence_object(s)) {
    switch (seq_kind(s)) {
      case SeqKind::Range: return num::add(I, seq_field(s, 1), num::mul(I, i, seq_field(s, 3)));
      case SeqKind::Naturals: return num::add(I, seq_field(s, 1), i);
      case SeqKind::Cycle: return vector_data(seq_field(s, 1))[i.as_fixnum() % seq_field(s, 2).as_fixnum()];
      case SeqKind::Vector:
      case SeqKind::String: {
        int64_t k = seq_field(s, 2).as_fixnum() + i.as_fixnum() * seq_field(s, 3).as_fixnum();
        Value base = seq_field(s, 1);
        return is_vector(base) ? vector_data(base)[k] : Value::character(string_data(base)[k]);
      }
      default: break;
    }
  }
  return i;  // a bignum count: the index itself
}

void hash_rows(Interp& I, Value h, int mode, RootedValues& out) {
  hash_each_in(h, HashOrder::Table, [&](Value k, Value v) {
    switch (mode) {
      case kHashKeys: out.push_back(k); break;
      case kHashValues: out.push_back(v); break;
      default: out.push_back(I.heap.cons(k, v)); break;
    }
    return true;
  });
}

int64_t list_length_of(Value l) {
  int64_t n = 0;
  for (; is_pair(l); l = cdr(l)) ++n;
  return n;
}

// How many values each element of a sequence has (1, or 2 for hashes and
// in-indexed), for the arity errors.
int values_per_element(Value s) {
  if (is_hash(s)) return 2;
  if (is_sequence_object(s)) {
    if (seq_kind(s) == SeqKind::Indexed) return 2;
    if (seq_kind(s) == SeqKind::Parallel) return int(list_length_of(seq_field(s, 1)));
    if (seq_kind(s) == SeqKind::Hash && seq_field(s, 2) == Value::fixnum(kHashBoth)) return 2;
  }
  return 1;
}

// The rows of (in-parallel s ...): one element of each sequence, as many
// rows as the shortest finite sequence has.
void parallel_rows(Interp& I, Value par, RootedValues& rows, const std::string& who) {
  RootedValues seqs(I.heap), columns(I.heap);
  int64_t shortest = -1;
  for (Value l = seq_field(par, 1); is_pair(l); l = cdr(l)) {
    Value seq = car(l);
    if (is_sequence_object(seq) && seq_kind(seq) != SeqKind::List && seq_kind(seq) != SeqKind::Hash &&
        seq_kind(seq) != SeqKind::Indexed && seq_kind(seq) != SeqKind::Parallel &&
        is_flonum(indexed_limit(I, seq))) {
      seqs.push_back(seq);  // infinite: read by index
      continue;
    }
    RootedValues items(I.heap);
    sequence_elements(I, seq, items, who);
    seqs.push_back(I.list_from(items.vec().data(), items.size()));
    if (shortest < 0 || int64_t(items.size()) < shortest) shortest = int64_t(items.size());
  }
  if (shortest < 0) throw_contract(I, "in-parallel", "all the sequences are infinite");
  for (int64_t i = 0; i < shortest; ++i) {
    RootedValues row(I.heap);
    for (size_t k = 0; k < seqs.size(); ++k) {
      Value seq = seqs[k];
      if (is_pair(seq)) {
        row.push_back(car(seq));
        seqs[k] = cdr(seq);
      } else {
        row.push_back(indexed_ref(I, seq, Value::fixnum(i)));
      }
    }
    // two values make a (first . second) row, more a list (see %for-seq-rows)
    rows.push_back(row.size() == 2 ? I.heap.cons(row[0], row[1]) : I.list_from(row.vec().data(), row.size()));
  }
}

// --- the runtime of the generic clause expansion ----------------------------

// (%for-seq e 'id): the normal form of a sequence for one identifier.
Value p_for_seq(Interp& I, Value* a, int) {
  Value s = a[0];
  auto who = [&] { return print_to_string(I, a[1], PrintStyle::Display); };
  if (is_pair(s) || s.is_null()) {
    if (!is_proper_list(s)) not_a_sequence(I, s, who());
    return s;
  }
  if (s.is_fixnum()) {
    if (s.as_fixnum() < 0) not_a_sequence(I, s, who());
    return s;
  }
  if (is_vector(s) || is_string(s)) return s;
  if (is_hash(s)) result_arity(I, 1, 2);
  if (is_racket_set(s)) {
    RootedValues keys(I.heap);
    hash_rows(I, racket_set_table(s), kHashKeys, keys);
    return I.list_from(keys.vec().data(), keys.size());
  }
  if (is_sequence_object(s)) {
    switch (seq_kind(s)) {
      case SeqKind::List: return seq_field(s, 1);
      case SeqKind::Range: return range_normal_form(I, s);
      case SeqKind::Naturals: return s;
      case SeqKind::Vector:
      case SeqKind::String: return s;
      case SeqKind::Hash: {
        int mode = int(seq_field(s, 2).as_fixnum());
        if (mode == kHashBoth) result_arity(I, 1, 2);
        RootedValues rows(I.heap);
        hash_rows(I, seq_field(s, 1), mode, rows);
        return I.list_from(rows.vec().data(), rows.size());
      }
      case SeqKind::Indexed: result_arity(I, 1, 2);
      case SeqKind::Value: return I.list({seq_field(s, 1)});
      case SeqKind::Cycle: return s;
      case SeqKind::Parallel: result_arity(I, 1, values_per_element(s));
    }
  }
  if (num::is_number(s) && num::is_exact_integer(s) && num::sign(I, s, "for") >= 0) return s;  // bignum count
  not_a_sequence(I, s, who());
}

// (%for-limit s): #f for a list, else the element count of an indexed form.
Value p_for_limit(Interp& I, Value* a, int) {
  if (is_pair(a[0]) || a[0].is_null()) return kFalse;
  return indexed_limit(I, a[0]);
}

// (%for-ref s i): element i of an indexed normal form.
Value p_for_ref(Interp& I, Value* a, int) { return indexed_ref(I, a[0], a[1]); }

// (%for-step s pos lim): (element . next position) of an indexed normal
// form, or #f at the end (also for the end of a list, pos = ()).
Value p_for_step(Interp& I, Value* a, int) {
  Value s = a[0], p = a[1], lim = a[2];
  if (lim.is_false()) return kFalse;
  if (p.is_fixnum() && lim.is_fixnum()) {
    if (p.as_fixnum() >= lim.as_fixnum()) return kFalse;
  } else if (num::compare(I, p, lim, "for") >= 0) {
    return kFalse;
  }
  Value elem = s == lim ? p : indexed_ref(I, s, p);
  return I.heap.cons(elem, num::add(I, p, Value::fixnum(1)));
}

// (%for-seq-rows e n 'ids): the elements of a sequence of n-valued elements.
Value p_for_seq_rows(Interp& I, Value* a, int) {
  Value s = a[0];
  int n = int(a[1].as_fixnum());
  RootedValues rows(I.heap);
  bool ok = false;
  if (n == 2 && is_hash(s)) {
    hash_rows(I, s, kHashBoth, rows);
    ok = true;
  } else if (n == 2 && is_sequence_object(s) && seq_kind(s) == SeqKind::Hash &&
             seq_field(s, 2) == Value::fixnum(kHashBoth)) {
    hash_rows(I, seq_field(s, 1), kHashBoth, rows);
    ok = true;
  } else if (is_sequence_object(s) && seq_kind(s) == SeqKind::Parallel && values_per_element(s) == n) {
    parallel_rows(I, s, rows, print_to_string(I, a[2], PrintStyle::Display));
    ok = true;
  } else if (n == 2 && is_sequence_object(s) && seq_kind(s) == SeqKind::Indexed) {
    RootedValues items(I.heap);
    sequence_elements(I, seq_field(s, 1), items, print_to_string(I, a[2], PrintStyle::Display));
    for (size_t i = 0; i < items.size(); ++i) rows.push_back(I.heap.cons(items[i], Value::fixnum(int64_t(i))));
    ok = true;
  }
  if (!ok) {
    // validate that it is a sequence at all, then report the arity
    bool seq = is_pair(s) || s.is_null() || is_vector(s) || is_string(s) || is_hash(s) || is_sequence_object(s) ||
               is_racket_set(s) ||
               (num::is_number(s) && num::is_exact_integer(s) && num::sign(I, s, "for") >= 0);
    if ((is_pair(s) || s.is_null()) && !is_proper_list(s)) seq = false;
    if (!seq) not_a_sequence(I, s, print_to_string(I, a[2], PrintStyle::Display));
    result_arity(I, n, values_per_element(s));
  }
  return I.list_from(rows.vec().data(), rows.size());
}

// (%for-check-list l) and friends: the argument checks of the in-* forms
// when the `for` expansion iterates without building a sequence object.
Value p_for_check_list(Interp& I, Value* a, int) {
  if (!is_proper_list(a[0])) throw_wrong_type(I, "in-list", "list?", a[0]);
  return a[0];
}
Value p_for_check_vector(Interp& I, Value* a, int) {
  if (!is_vector(a[0])) throw_wrong_type(I, "in-vector", "vector", a[0]);
  return a[0];
}
Value p_for_check_string(Interp& I, Value* a, int) {
  if (!is_string(a[0])) throw_wrong_type(I, "in-string", "string", a[0]);
  return a[0];
}
Value p_for_check_range(Interp& I, Value* a, int n) {
  for (int i = 0; i < n; ++i)
    if (!num::is_real(a[i])) throw_wrong_type(I, "in-range", "real?", a[i]);
  return kVoid;
}
Value p_for_check_naturals(Interp& I, Value* a, int) {
  if (!(num::is_number(a[0]) && num::is_exact_integer(a[0]) && num::sign(I, a[0], "in-naturals") >= 0))
    throw_wrong_type(I, "in-naturals", "exact-nonnegative-integer?", a[0]);
  return a[0];
}
// (%for-hash-rows h mode 'who): keys, values or (key . value) pairs.
Value p_for_hash_rows(Interp& I, Value* a, int) {
  if (!is_hash(a[0])) throw_wrong_type(I, std::string(symbol_name(a[2])), "hash?", a[0]);
  RootedValues rows(I.heap);
  hash_rows(I, a[0], int(a[1].as_fixnum()), rows);
  return I.list_from(rows.vec().data(), rows.size());
}
// (%for-check-length n 'who): the #:length of for/vector.
Value p_for_check_length(Interp& I, Value* a, int) {
  if (!(num::is_number(a[0]) && num::is_exact_integer(a[0]) && num::sign(I, a[0], "for/vector") >= 0))
    throw_wrong_type(I, std::string(symbol_name(a[1])), "exact-nonnegative-integer?", a[0]);
  return a[0];
}

// (%for-append-reversed acc): (apply append (reverse acc)); the last list
// is shared, as append shares it.
Value p_for_append_reversed(Interp& I, Value* a, int) {
  Value acc = a[0];
  if (acc.is_null()) return kNull;
  Value result = car(acc);
  for (Value l = cdr(acc); is_pair(l); l = cdr(l)) {
    Value piece = car(l);
    if (!is_proper_list(piece)) throw_wrong_type(I, "append", "list?", piece);
    size_t len = 0;
    for (Value x = piece; is_pair(x); x = cdr(x)) ++len;
    result = copy_prefix(I, piece, len, result);
  }
  return result;
}

// --- the sequence constructors -------------------------------------------------

Value p_in_range(Interp& I, Value* a, int n) {
  for (int i = 0; i < n; ++i)
    if (!num::is_real(a[i])) throw_wrong_type(I, "in-range", "real?", a[i]);
  Value start = n == 1 ? Value::fixnum(0) : a[0];
  Value end = n == 1 ? a[0] : a[1];
  Value step = n == 3 ? a[2] : Value::fixnum(1);
  return make_sequence(I, SeqKind::Range, true, start, end, step);
}

Value p_in_naturals(Interp& I, Value* a, int n) {
  Value start = n == 0 ? Value::fixnum(0) : a[0];
  if (n == 1) p_for_check_naturals(I, a, 1);
  return make_sequence(I, SeqKind::Naturals, true, start);
}

Value p_in_list(Interp& I, Value* a, int) {
  if (!is_proper_list(a[0])) throw_wrong_type(I, "in-list", "list?", a[0]);
  return make_sequence(I, SeqKind::List, true, a[0]);
}

// (in-vector v [start [stop [step]]]) and in-string: the index range.
Value indexed_sequence(Interp& I, Value* a, int n, bool vector) {
  const char* who = vector ? "in-vector" : "in-string";
  Value base = a[0];
  if (vector ? !is_vector(base) : !is_string(base)) throw_wrong_type(I, who, vector ? "vector" : "string", base);
  int64_t len = int64_t(vector ? vector_length(base) : string_length(base));
  auto index_arg = [&](int i, int64_t dflt) -> int64_t {
    if (i >= n || a[i].is_false()) return dflt;
    if (!a[i].is_fixnum() || a[i].as_fixnum() < 0) throw_wrong_type(I, who, "exact-nonnegative-integer?", a[i]);
    return a[i].as_fixnum();
  };
  int64_t start = index_arg(1, 0);
  int64_t stop = index_arg(2, len);
  int64_t step = 1;
  if (n > 3) {
    if (!a[3].is_fixnum() || a[3].as_fixnum() == 0) throw_wrong_type(I, who, "(and/c exact-integer? (not/c zero?))", a[3]);
    step = a[3].as_fixnum();
  }
  auto out_of_range = [&](const char* which, Value index, int64_t lo, int64_t hi) {
    std::string w(which);
    throw_exn(I, ExnKind::Contract,
              std::string(who) + ": " + w + " is out of range\n  " + w + ": " + print_to_string(I, index, PrintStyle::Print) +
                  "\n  valid range: [" + std::to_string(lo) + ", " + std::to_string(hi) + "]\n  " +
                  (vector ? "vector" : "string") + ": " + print_to_string(I, base, PrintStyle::Print));
  };
  if (start >= len && !(start == 0 && len == 0)) out_of_range("starting index", a[1], 0, len - 1);
  if (stop > len || stop < (step > 0 ? start : -1)) out_of_range("stopping index", a[2], step > 0 ? start : -1, len);
  int64_t count = 0;
  if (step > 0 && stop > start) count = (stop - start + step - 1) / step;
  if (step < 0 && start > stop) count = (start - stop - step - 1) / -step;
  if (start == 0 && step == 1 && count == len) return make_sequence(I, vector ? SeqKind::Vector : SeqKind::String, false, base, Value::fixnum(0), Value::fixnum(1), Value::fixnum(len));
  return make_sequence(I, vector ? SeqKind::Vector : SeqKind::String, false, base, Value::fixnum(start),
                       Value::fixnum(step), Value::fixnum(count));
}
Value p_in_vector(Interp& I, Value* a, int n) { return indexed_sequence(I, a, n, true); }
Value p_in_string(Interp& I, Value* a, int n) { return indexed_sequence(I, a, n, false); }

Value hash_sequence(Interp& I, Value h, int mode, const char* who) {
  if (!is_hash(h)) throw_wrong_type(I, who, "hash?", h);
  return make_sequence(I, SeqKind::Hash, false, h, Value::fixnum(mode));
}
Value p_in_hash(Interp& I, Value* a, int) { return hash_sequence(I, a[0], kHashBoth, "in-hash"); }
Value p_in_hash_keys(Interp& I, Value* a, int) { return hash_sequence(I, a[0], kHashKeys, "in-hash-keys"); }
Value p_in_hash_values(Interp& I, Value* a, int) { return hash_sequence(I, a[0], kHashValues, "in-hash-values"); }
Value p_in_hash_pairs(Interp& I, Value* a, int) { return hash_sequence(I, a[0], kHashPairs, "in-hash-pairs"); }

bool is_sequence_value(Interp& I, Value s) {
  if (is_pair(s) || s.is_null()) return is_proper_list(s);
  if (is_vector(s) || is_string(s) || is_hash(s) || is_sequence_object(s) || is_racket_set(s)) return true;
  return num::is_number(s) && num::is_exact_integer(s) && num::sign(I, s, "sequence?") >= 0;
}

Value p_in_indexed(Interp& I, Value* a, int) {
  if (!is_sequence_value(I, a[0])) throw_wrong_type(I, "in-indexed", "sequence?", a[0]);
  return make_sequence(I, SeqKind::Indexed, false, a[0]);
}
Value p_in_value(Interp& I, Value* a, int) { return make_sequence(I, SeqKind::Value, false, a[0]); }

// (in-cycle s ...): the elements of the sequences, one after the other, forever.
Value p_in_cycle(Interp& I, Value* a, int n) {
  RootedValues items(I.heap);
  for (int i = 0; i < n; ++i) {
    if (!is_sequence_value(I, a[i])) throw_wrong_type(I, "in-cycle", "sequence?", a[i]);
    sequence_elements(I, a[i], items, "in-cycle");
  }
  Value v = I.make_vector(items.size(), kFalse);
  for (size_t i = 0; i < items.size(); ++i) vector_data(v)[i] = items[i];
  return make_sequence(I, SeqKind::Cycle, false, v, Value::fixnum(int64_t(items.size())));
}

// (in-parallel s ...): the sequences in lockstep, one value per sequence.
Value p_in_parallel(Interp& I, Value* a, int n) {
  for (int i = 0; i < n; ++i)
    if (!is_sequence_value(I, a[i])) throw_wrong_type(I, "in-parallel", "sequence?", a[i]);
  if (n == 1) return a[0];
  return make_sequence(I, SeqKind::Parallel, false, I.list_from(a, size_t(n)));
}

Value p_sequence_p(Interp& I, Value* a, int) { return Value::boolean(is_sequence_value(I, a[0])); }

Value p_sequence_to_list(Interp& I, Value* a, int) {
  if (!is_sequence_value(I, a[0])) throw_wrong_type(I, "sequence->list", "sequence?", a[0]);
  RootedValues items(I.heap);
  sequence_elements(I, a[0], items, "sequence->list");
  return I.list_from(items.vec().data(), items.size());
}

const PrimDef kSequencePrims[] = {
    {"%for-seq", p_for_seq, 2, 2},
    {"%for-limit", p_for_limit, 1, 1},
    {"%for-ref", p_for_ref, 2, 2},
    {"%for-step", p_for_step, 3, 3},
    {"%for-seq-rows", p_for_seq_rows, 3, 3},
    {"%for-check-list", p_for_check_list, 1, 1},
    {"%for-check-vector", p_for_check_vector, 1, 1},
    {"%for-check-string", p_for_check_string, 1, 1},
    {"%for-check-range", p_for_check_range, 1, 3},
    {"%for-check-naturals", p_for_check_naturals, 1, 1},
    {"%for-hash-rows", p_for_hash_rows, 3, 3},
    {"%for-check-length", p_for_check_length, 2, 2},
    {"%for-append-reversed", p_for_append_reversed, 1, 1},
    {"in-range", p_in_range, 1, 3},
    {"in-naturals", p_in_naturals, 0, 1},
    {"in-list", p_in_list, 1, 1},
    {"in-vector", p_in_vector, 1, 4},
    {"in-string", p_in_string, 1, 4},
    {"in-hash", p_in_hash, 1, 1},
    {"in-hash-keys", p_in_hash_keys, 1, 1},
    {"in-hash-values", p_in_hash_values, 1, 1},
    {"in-hash-pairs", p_in_hash_pairs, 1, 1},
    {"in-indexed", p_in_indexed, 1, 1},
    {"in-value", p_in_value, 1, 1},
    {"in-cycle", p_in_cycle, 0, -1},
    {"in-parallel", p_in_parallel, 0, -1},
    {"sequence?", p_sequence_p, 1, 1},
    {"sequence->list", p_sequence_to_list, 1, 1},
};

}  // namespace

bool is_sequence_object(Value v) {
  if (!is_type(v, Type::Native)) return false;
  auto slot = reinterpret_cast<const NativeSlot*>(as_generic(v)->raw());
  return slot->ptr == &kSequenceTag;
}

void sequence_elements(Interp& I, Value s, RootedValues& out, const std::string& who) {
  if (is_pair(s) || s.is_null()) {
    if (!is_proper_list(s)) not_a_sequence(I, s, who);
    for (; is_pair(s); s = cdr(s)) out.push_back(car(s));
    return;
  }
  if (is_hash(s)) result_arity(I, 1, 2);
  if (is_racket_set(s)) {
    hash_rows(I, racket_set_table(s), kHashKeys, out);
    return;
  }
  if (is_sequence_object(s)) {
    switch (seq_kind(s)) {
      case SeqKind::List: sequence_elements(I, seq_field(s, 1), out, who); return;
      case SeqKind::Hash: {
        int mode = int(seq_field(s, 2).as_fixnum());
        if (mode == kHashBoth) result_arity(I, 1, 2);
        hash_rows(I, seq_field(s, 1), mode, out);
        return;
      }
      case SeqKind::Indexed: result_arity(I, 1, 2);
      case SeqKind::Value: out.push_back(seq_field(s, 1)); return;
      case SeqKind::Range: s = range_normal_form(I, s); break;
      default: break;
    }
  }
  if (!(s.is_fixnum() || is_vector(s) || is_string(s) || is_sequence_object(s) ||
        (num::is_number(s) && num::is_exact_integer(s))))
    not_a_sequence(I, s, who);
  if (s.is_fixnum() && s.as_fixnum() < 0) not_a_sequence(I, s, who);
  Value lim = indexed_limit(I, s);
  if (is_flonum(lim)) throw_contract(I, "sequence->list", "the sequence is infinite");
  for (Value i = Value::fixnum(0); num::compare(I, i, lim, "for") < 0; i = num::add(I, i, Value::fixnum(1)))
    out.push_back(s == lim ? i : indexed_ref(I, s, i));
}

void register_sequence_primitives(Interp& I) { I.define_primitives(kSequencePrims); }

}  // namespace ergo
