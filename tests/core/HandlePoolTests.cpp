// SPDX-License-Identifier: MIT
#include "penumbra/core/HandlePool.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace penumbra {
namespace {

struct TestTag;
using TestPool = HandlePool<int, TestTag>;
using TestHandle = TestPool::HandleType;

TEST(HandlePool, StaleHandleRejectedAfterDestroy) {
    TestPool pool;
    const TestHandle h = pool.create(7);
    ASSERT_TRUE(pool.contains(h));
    EXPECT_EQ(*pool.get(h), 7);
    ASSERT_TRUE(pool.destroy(h).has_value());
    EXPECT_FALSE(pool.contains(h));
    EXPECT_EQ(pool.get(h), nullptr);
    EXPECT_FALSE(pool.destroy(h).has_value());
    EXPECT_EQ(pool.size(), 0u);
}

TEST(HandlePool, StaleHandleRejectedAfterSlotReuse) {
    TestPool pool;
    const TestHandle old = pool.create(1);
    pool.destroy(old);
    const TestHandle fresh = pool.create(2);
    ASSERT_EQ(fresh.index(), old.index());
    EXPECT_NE(fresh.generation(), old.generation());
    EXPECT_FALSE(pool.contains(old));
    EXPECT_EQ(pool.get(old), nullptr);
    EXPECT_FALSE(pool.destroy(old).has_value());
    ASSERT_NE(pool.get(fresh), nullptr);
    EXPECT_EQ(*pool.get(fresh), 2);
}

TEST(HandlePool, NullHandleIsNeverContained) {
    TestPool pool;
    pool.create(1);
    EXPECT_FALSE(pool.contains(TestHandle{}));
    EXPECT_EQ(pool.get(TestHandle{}), nullptr);
}

TEST(HandlePool, GenerationWrapNeverYieldsNullAndRejectsStale) {
    TestPool pool;
    TestHandle previous = pool.create(0);
    for (int i = 1; i < 3 * 4096; ++i) {
        pool.destroy(previous);
        const TestHandle h = pool.create(i);
        ASSERT_FALSE(h.isNull());
        ASSERT_EQ(h.index(), previous.index());
        ASSERT_FALSE(pool.contains(previous));
        ASSERT_TRUE(pool.contains(h));
        previous = h;
    }
}

TEST(HandlePool, FullPoolReturnsNullAndLastSlotWrapsWithoutNull) {
    TestPool pool;
    TestHandle last;
    for (;;) {
        const TestHandle h = pool.create(0);
        if (h.isNull()) break;
        last = h;
    }
    EXPECT_EQ(pool.size(), size_t(TestHandle::kIndexMask));
    ASSERT_FALSE(last.isNull());
    for (uint32_t i = 0; i < 2 * (TestHandle::kGenerationMask + 1); ++i) {
        pool.destroy(last);
        const TestHandle h = pool.create(1);
        ASSERT_FALSE(h.isNull());
        ASSERT_EQ(h.index(), last.index());
        ASSERT_FALSE(pool.contains(last));
        last = h;
    }
}

TEST(HandlePool, GrowsToTenThousand) {
    TestPool pool;
    std::vector<TestHandle> handles;
    std::set<uint32_t> bits;
    for (int i = 0; i < 10000; ++i) {
        handles.push_back(pool.create(i));
        bits.insert(handles.back().bits);
    }
    EXPECT_EQ(pool.size(), 10000u);
    EXPECT_EQ(bits.size(), 10000u);
    for (int i = 0; i < 10000; ++i) {
        ASSERT_NE(pool.get(handles[i]), nullptr);
        ASSERT_EQ(*pool.get(handles[i]), i);
    }
}

TEST(HandlePool, ForEachVisitsLiveOnly) {
    TestPool pool;
    std::vector<TestHandle> handles;
    for (int i = 0; i < 100; ++i) handles.push_back(pool.create(i));
    for (int i = 0; i < 100; i += 2) pool.destroy(handles[i]);
    pool.create(1000); // reuses a freed slot

    std::set<int> seen;
    pool.forEach([&](TestHandle h, int& value) {
        EXPECT_TRUE(pool.contains(h));
        EXPECT_TRUE(seen.insert(value).second);
    });
    std::set<int> expected{1000};
    for (int i = 1; i < 100; i += 2) expected.insert(i);
    EXPECT_EQ(seen, expected);

    const TestPool& constPool = pool;
    size_t count = 0;
    constPool.forEach([&](TestHandle, const int&) { ++count; });
    EXPECT_EQ(count, pool.size());
}

} // namespace
} // namespace penumbra
