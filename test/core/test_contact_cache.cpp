// Contact cache: one contact per body pair, found from either body, lists per body that
// stay consistent through any sequence of makes and drops, and dropped slots reused.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "domino_sim/core/contact_cache.h"
#include "domino_sim/core/scene.h"

using namespace domino_sim::core;

namespace {

std::set<int> listOf(const ContactCache& c, int body) {
  std::set<int> out;
  for (int k = c.first(body); k >= 0; k = c.next(k, body)) {
    EXPECT_TRUE(out.insert(k).second) << "contact " << k << " twice in body " << body << "'s list";
    EXPECT_TRUE(c.link(k).a == body || c.link(k).b == body);
  }
  return out;
}

}  // namespace

TEST(ContactCache, PairsAreFoundFromEitherBodyAndKeyedInOrder) {
  ContactCache c;
  c.reset(10, 4);
  const int k = c.create(7, 3);
  EXPECT_EQ(c.link(k).a, 3);
  EXPECT_EQ(c.link(k).b, 7);
  EXPECT_EQ(c.find(3, 7), k);
  EXPECT_EQ(c.find(7, 3), k);
  EXPECT_EQ(c.find(3, 8), -1);
  const int k2 = c.create(2, 9);
  EXPECT_LT(c.key(k2), c.key(k)) << "(2, 9) sorts before (3, 7)";
  EXPECT_EQ(c.size(), 2u);
}

TEST(ContactCache, RandomMakesAndDropsKeepTheListsConsistent) {
  const int n = 40;
  ContactCache c;
  c.reset(n, 16);
  std::map<std::pair<int, int>, int> ref;  // pair -> index
  Rng rng(11);
  std::size_t max_index = 0;
  for (int op = 0; op < 20000; ++op) {
    const int i = static_cast<int>(rng.uniform() * n), j = static_cast<int>(rng.uniform() * n);
    if (i == j) continue;
    const std::pair<int, int> key(std::min(i, j), std::max(i, j));
    const auto it = ref.find(key);
    if (it == ref.end()) {
      ASSERT_EQ(c.find(i, j), -1);
      const int k = c.create(i, j);
      c.at(k).last_depth = key.first * 1000.0 + key.second;  // a payload to check
      ref[key] = k;
      max_index = std::max<std::size_t>(max_index, k);
    } else {
      ASSERT_EQ(c.find(i, j), it->second);
      EXPECT_EQ(c.at(it->second).last_depth, key.first * 1000.0 + key.second);
      c.destroy(it->second);
      ref.erase(it);
    }
    if (op % 500 == 0) {
      for (int b = 0; b < n; ++b) {
        std::set<int> want;
        for (const auto& kv : ref)
          if (kv.first.first == b || kv.first.second == b) want.insert(kv.second);
        ASSERT_EQ(listOf(c, b), want) << "body " << b << " after " << op << " operations";
      }
    }
  }
  EXPECT_EQ(c.size(), ref.size());
  EXPECT_LT(max_index, 2 * ref.size() + 64) << "dropped slots should be reused";
}

TEST(ContactCache, ANewContactStartsFresh) {
  ContactCache c;
  c.reset(4, 4);
  const int k = c.create(0, 1);
  c.at(k).state.active = true;
  c.at(k).hist.count = 2;
  c.destroy(k);
  const int k2 = c.create(2, 3);
  EXPECT_EQ(k2, k) << "the slot is reused";
  EXPECT_FALSE(c.at(k2).state.active);
  EXPECT_EQ(c.at(k2).hist.count, 0);
  EXPECT_FALSE(c.at(k2).have_last_depth);
}
