// test_hash.cpp — unit tests of the hash tables: the persistent trie against a model, order, hashing.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <random>
#include <string>

#include "api/boot.hpp"
#include "front/eval.hpp"
#include "core/interp.hpp"
#include "data/equal.hpp"
#include "data/hash.hpp"

using namespace ergo;

namespace {

using Model = std::map<int64_t, int64_t>;

// The table's entries as a model (keys and values are fixnums).
Model contents(Value h) {
  Model m;
  hash_each_in(h, HashOrder::Table, [&](Value k, Value v) {
    m[k.as_fixnum()] = v.as_fixnum();
    return true;
  });
  return m;
}

std::vector<int64_t> key_order(Value h) {
  std::vector<int64_t> keys;
  hash_each_in(h, HashOrder::Table, [&](Value k, Value) {
    keys.push_back(k.as_fixnum());
    return true;
  });
  return keys;
}

// Random updates of persistent versions, each checked against its model.
void check_random_updates(Interp& I, int steps, int64_t key_range, unsigned seed) {
  std::mt19937 rng(seed);
  RootedValues versions(I.heap);
  std::vector<Model> models;
  versions.push_back(make_hash_table(I, HashKind::Eqv, false));
  models.emplace_back();
  for (int step = 0; step < steps; ++step) {
    size_t from = rng() % versions.size();
    Value h = versions[from];
    Model m = models[from];
    int64_t key = int64_t(rng() % uint64_t(key_range)) * ((rng() & 1) ? 1 : -977);
    if (rng() % 3 == 0) {
      h = hash_without(I, h, Value::fixnum(key));
      m.erase(key);
    } else {
      h = hash_with(I, h, Value::fixnum(key), Value::fixnum(step));
      m[key] = step;
    }
    REQUIRE(hash_count(h) == m.size());
    if (versions.size() < 64) {
      versions.push_back(h);
      models.push_back(m);
    } else {
      versions[from] = h;
      models[from] = m;
    }
  }
  for (size_t i = 0; i < versions.size(); ++i) {
    CHECK(contents(versions[i]) == models[i]);
    for (auto& [k, v] : models[i]) CHECK(hash_lookup(I, versions[i], Value::fixnum(k)) == Value::fixnum(v));
    CHECK(hash_lookup(I, versions[i], Value::fixnum(key_range * 5000)).is_undefined());
  }
}

}  // namespace

TEST_CASE("persistent tables agree with a model under random updates", "[hash]") {
  Interp I;
  boot(I);
  check_random_updates(I, 20000, 5000, 1);
  check_random_updates(I, 20000, 40, 2);  // dense: many removals down to empty
}

TEST_CASE("persistent tables survive collections in the middle of updates", "[hash][gc]") {
  Interp I;
  boot(I);
  I.heap.set_stress(3);
  check_random_updates(I, 3000, 300, 3);
  I.heap.set_stress(0);
}

TEST_CASE("the trie is canonical: its order depends only on the keys", "[hash]") {
  Interp I;
  boot(I);
  std::vector<int64_t> keys;
  for (int64_t i = 0; i < 500; ++i) keys.push_back(i * 37 - 4000);
  RootedValues tables(I.heap);
  std::mt19937 rng(7);
  for (int round = 0; round < 4; ++round) {
    std::shuffle(keys.begin(), keys.end(), rng);
    Value h = make_hash_table(I, HashKind::Eq, false);
    // insert extra keys and remove them again: the shape must not remember
    for (int64_t k : keys) h = hash_with(I, h, Value::fixnum(k), Value::fixnum(k));
    for (int64_t k = 0; k < 300; ++k) h = hash_with(I, h, Value::fixnum(100000 + k * 16), kTrue);
    for (int64_t k = 0; k < 300; ++k) h = hash_without(I, h, Value::fixnum(100000 + k * 16));
    tables.push_back(h);
  }
  for (size_t i = 1; i < tables.size(); ++i) CHECK(key_order(tables[i]) == key_order(tables[0]));
}

TEST_CASE("small fixnum keys iterate in Racket's order", "[hash]") {
  Interp I;
  boot(I);
  Value h = make_hash_table(I, HashKind::Eq, false);
  for (int64_t i = 0; i < 20; ++i) h = hash_with(I, h, Value::fixnum(i), Value::fixnum(i));
  std::vector<int64_t> racket{4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 0, 16, 1, 17, 2, 18, 3, 19};
  CHECK(key_order(h) == racket);
}

TEST_CASE("mutable tables keep insertion order and survive rehashing", "[hash]") {
  Interp I;
  boot(I);
  Value h = make_hash_table(I, HashKind::Equal, true);
  for (int64_t i = 0; i < 5000; ++i) hash_put(I, h, Value::fixnum(i * 1024), Value::fixnum(i));
  for (int64_t i = 0; i < 5000; i += 2) CHECK(hash_delete(I, h, Value::fixnum(i * 1024)));
  CHECK(hash_count(h) == 2500);
  std::vector<int64_t> order = key_order(h);
  REQUIRE(order.size() == 2500);
  for (size_t i = 0; i < order.size(); ++i) CHECK(order[i] == int64_t(2 * i + 1) * 1024);
  CHECK(hash_lookup(I, h, Value::fixnum(1024)) == Value::fixnum(1));
  CHECK(hash_lookup(I, h, Value::fixnum(0)).is_undefined());
}

TEST_CASE("equal? values have equal hash codes", "[hash]") {
  Interp I;
  boot(I);
  const char* pairs[][2] = {
      {"(list 1 2 (vector 3 \"x\"))", "'(1 2 #(3 \"x\"))"},
      {"(string-append \"ab\" \"c\")", "\"abc\""},
      {"(box (list 'a))", "'#&(a)"},
      {"(let ((h (make-hash))) (hash-set! h 'a 1) (hash-set! h 'b 2) h)",
       "(let ((h (make-hash))) (hash-set! h 'b 2) (hash-set! h 'a 1) h)"},
      {"(hash 'x 1 'y 2)", "(hash 'y 2 'x 1)"},
      {"2.5", "2.5"},
  };
  for (auto& p : pairs) {
    Value a = eval_string(I, p[0], "test");
    RootedValue keep(I.heap, a);
    Value b = eval_string(I, p[1], "test");
    REQUIRE(equal(I, a, b));
    CHECK(equal_hash(a) == equal_hash(b));
  }
  CHECK(eqv_hash(eval_string(I, "1.5", "test")) == eqv_hash(eval_string(I, "1.5", "test")));
  CHECK(eq_hash(I.intern("george")) == (symbol_hash(I.intern("george")) & kHashMask));
  CHECK(eq_hash(Value::fixnum(-1)) == kHashMask);
}
