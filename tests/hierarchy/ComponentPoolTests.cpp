// SPDX-License-Identifier: MIT
#include "penumbra/hierarchy/ComponentPool.h"
#include "penumbra/hierarchy/HierarchyContext.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <random>
#include <set>
#include <vector>

namespace penumbra {
namespace {

struct Value {
    int v = 0;
};

// Model: entity index -> (entity with generation, value).
using Model = std::map<uint32_t, std::pair<Entity, int>>;

void expectMatchesModel(const ComponentPool<Value>& pool, const Model& model) {
    ASSERT_TRUE(pool.isConsistent());
    ASSERT_EQ(pool.size(), model.size());
    ASSERT_EQ(pool.entities().size(), pool.components().size());
    for (size_t i = 0; i < pool.size(); ++i) {
        const Entity e = pool.entities()[i];
        const auto it = model.find(e.index());
        ASSERT_NE(it, model.end());
        ASSERT_EQ(it->second.first, e);
        ASSERT_EQ(pool.components()[i].v, it->second.second);
        ASSERT_EQ(pool.get(e), &pool.components()[i]);
    }
}

TEST(ComponentPool, RandomizedAgainstMapModel) {
    ComponentPool<Value> pool;
    Model model;
    std::mt19937 rng(12345);
    constexpr uint32_t kIndices = 200;
    for (int op = 0; op < 20000; ++op) {
        const Entity e = Entity::make(rng() % kIndices, rng() % 2);
        const auto it = model.find(e.index());
        const bool inModel = it != model.end() && it->second.first == e;
        switch (rng() % 4) {
        case 0:
        case 1: {
            const int value = int(rng() % 100000);
            Value& stored = pool.add(e, Value{value});
            ASSERT_EQ(stored.v, value);
            model[e.index()] = {e, value};
            break;
        }
        case 2:
            pool.remove(e);
            if (inModel) model.erase(it);
            break;
        default: {
            const Value* got = pool.get(e);
            ASSERT_EQ(got != nullptr, inModel);
            ASSERT_EQ(pool.has(e), inModel);
            if (inModel) {
                ASSERT_EQ(got->v, it->second.second);
            }
            break;
        }
        }
        expectMatchesModel(pool, model);
        if (HasFatalFailure()) FAIL() << "after op " << op;
    }
}

TEST(ComponentPool, RejectsStaleGenerationAndNull) {
    ComponentPool<Value> pool;
    const Entity e = Entity::make(5, 3);
    pool.add(e, Value{1});
    EXPECT_TRUE(pool.has(e));
    EXPECT_FALSE(pool.has(Entity::make(5, 4)));
    EXPECT_EQ(pool.get(Entity::make(5, 2)), nullptr);
    EXPECT_FALSE(pool.has(Entity{}));
    pool.remove(Entity::make(5, 4)); // stale: must not remove e's component
    EXPECT_TRUE(pool.has(e));
}

TEST(ComponentPool, AddReplacesInPlace) {
    ComponentPool<Value> pool;
    const Entity a = Entity::make(1, 0), b = Entity::make(2, 0);
    pool.add(a, Value{1});
    pool.add(b, Value{2});
    pool.add(a, Value{3});
    EXPECT_EQ(pool.size(), 2u);
    EXPECT_EQ(pool.get(a)->v, 3);
    EXPECT_EQ(pool.entities()[0], a);
}

TEST(ComponentPool, SwapAndPopKeepsOthersReachable) {
    ComponentPool<Value> pool;
    std::vector<Entity> es;
    for (uint32_t i = 0; i < 10; ++i) {
        es.push_back(Entity::make(i * 7, 1));
        pool.add(es.back(), Value{int(i)});
    }
    pool.remove(es[0]);
    pool.remove(es[9]);
    pool.remove(es[4]);
    EXPECT_TRUE(pool.isConsistent());
    EXPECT_EQ(pool.size(), 7u);
    for (uint32_t i : {1u, 2u, 3u, 5u, 6u, 7u, 8u}) EXPECT_EQ(pool.get(es[i])->v, int(i));
}

TEST(ComponentPool, MoveOnlyComponents) {
    ComponentPool<std::unique_ptr<int>> pool;
    const Entity a = Entity::make(0, 0), b = Entity::make(1, 0);
    pool.add(a, std::make_unique<int>(1));
    pool.add(b, std::make_unique<int>(2));
    pool.remove(a);
    ASSERT_NE(pool.get(b), nullptr);
    EXPECT_EQ(**pool.get(b), 2);
}

struct A {
    int v = 0;
};
struct B {
    int v = 0;
};
struct C {
    int v = 0;
};

TEST(ComponentPool, EachVisitsExactlyTheIntersection) {
    HierarchyContext ctx;
    std::mt19937 rng(99);
    std::set<uint32_t> expectedAB, expectedABC;
    std::vector<Entity> all;
    for (int i = 0; i < 2000; ++i) {
        const Entity e = ctx.createEntity();
        all.push_back(e);
        const bool hasA = rng() % 2 == 0, hasB = rng() % 3 == 0, hasC = rng() % 5 == 0;
        if (hasA) ctx.add(e, A{i});
        if (hasB) ctx.add(e, B{i});
        if (hasC) ctx.add(e, C{i});
        if (hasA && hasB) expectedAB.insert(e.bits);
        if (hasA && hasB && hasC) expectedABC.insert(e.bits);
    }
    // Destroyed entities must not be visited, and slot reuse must not resurrect components.
    for (int i = 0; i < 2000; i += 7) {
        expectedAB.erase(all[i].bits);
        expectedABC.erase(all[i].bits);
        ctx.destroyEntity(all[i]);
    }
    for (int i = 0; i < 50; ++i) ctx.createEntity();

    std::multiset<uint32_t> visitedAB;
    ctx.each<A, B>([&](Entity e, A& a, B& b) {
        EXPECT_EQ(a.v, b.v);
        visitedAB.insert(e.bits);
    });
    EXPECT_EQ(std::set<uint32_t>(visitedAB.begin(), visitedAB.end()), expectedAB);
    EXPECT_EQ(visitedAB.size(), expectedAB.size());

    std::multiset<uint32_t> visitedCBA;
    ctx.each<C, B, A>([&](Entity e, C&, B&, A&) { visitedCBA.insert(e.bits); });
    EXPECT_EQ(std::set<uint32_t>(visitedCBA.begin(), visitedCBA.end()), expectedABC);
    EXPECT_EQ(visitedCBA.size(), expectedABC.size());
}

TEST(ComponentPool, EachWithMissingPoolVisitsNothing) {
    HierarchyContext ctx;
    const Entity e = ctx.createEntity();
    ctx.add(e, A{1});
    int visits = 0;
    ctx.each<A, B>([&](Entity, A&, B&) { ++visits; });
    EXPECT_EQ(visits, 0);
    ctx.each<A>([&](Entity, A&) { ++visits; });
    EXPECT_EQ(visits, 1);
}

TEST(ComponentPool, EachAllowsRemovingVisitedComponent) {
    HierarchyContext ctx;
    std::set<uint32_t> expected;
    for (int i = 0; i < 100; ++i) {
        const Entity e = ctx.createEntity();
        ctx.add(e, A{i});
        expected.insert(e.bits);
    }
    std::set<uint32_t> visited;
    ctx.each<A>([&](Entity e, A&) {
        EXPECT_TRUE(visited.insert(e.bits).second);
        ctx.remove<A>(e);
    });
    EXPECT_EQ(visited, expected);
    int left = 0;
    ctx.each<A>([&](Entity, A&) { ++left; });
    EXPECT_EQ(left, 0);
}

} // namespace
} // namespace penumbra
