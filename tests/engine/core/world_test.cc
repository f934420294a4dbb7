#include "engine/core/world.h"

#include <gtest/gtest.h>

#include "engine/core/errors.h"

namespace ohprl {
namespace {

struct Pose {
  OHPRL_COMPONENT(Pose);
  double x = 0;
  double y = 0;
};

struct Counter {
  OHPRL_RESOURCE(Counter);
  int value = 7;
};

struct NeedsSize {
  OHPRL_RESOURCE(NeedsSize);
  explicit NeedsSize(int n) : size(n) {}
  int size;
};

TEST(World, ComponentsAreDenseValueInitialisedArraysOfOneElementPerEntity) {
  World world(5, 0);
  world.add_component<Pose>();
  Span<Pose> poses = world.components<Pose>();
  ASSERT_EQ(poses.size(), 5u);
  for (const Pose& p : poses) EXPECT_EQ(p.x, 0.0);
  poses[3].x = 2.5;
  // contiguous: element i is at data() + i
  EXPECT_EQ(&world.components<Pose>()[3], world.components<Pose>().data() + 3);
  EXPECT_EQ(world.components<Pose>()[3].x, 2.5);
}

TEST(World, ResourcesAreSingletons) {
  World world(2, 0);
  EXPECT_FALSE(world.has<Counter>());
  EXPECT_TRUE(world.add_default(data_id<Counter>()));
  EXPECT_EQ(world.resource<Counter>().value, 7);
  world.resource<Counter>().value = 9;
  EXPECT_EQ(world.resource<Counter>().value, 9);
  world.emplace_resource<Counter>();  // replaces
  EXPECT_EQ(world.resource<Counter>().value, 7);
}

TEST(World, ResourceWithoutDefaultConstructorIsNotCreatedByDefault) {
  World world(1, 0);
  EXPECT_FALSE(world.add_default(data_id<NeedsSize>()));
  EXPECT_FALSE(world.has<NeedsSize>());
  world.emplace_resource<NeedsSize>(4);
  EXPECT_EQ(world.resource<NeedsSize>().size, 4);
}

TEST(World, MissingDataIsAnErrorNamingIt) {
  World world(1, 0);
  try {
    (void)world.components<Pose>();
    FAIL() << "expected an exception";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("component 'Pose'"), std::string::npos) << e.what();
  }
}

TEST(World, TickAdvances) {
  World world(0, 3);
  EXPECT_EQ(world.tick(), 0u);
  world.advance_tick();
  world.advance_tick();
  EXPECT_EQ(world.tick(), 2u);
  EXPECT_EQ(world.seed(), 3u);
}

TEST(DataRegistry, FindsTypesByNameAndKind) {
  const DataId pose = data_id<Pose>();
  const DataId counter = data_id<Counter>();
  EXPECT_NE(pose, counter);
  EXPECT_EQ(DataRegistry::instance().find("Pose"), pose);
  EXPECT_EQ(DataRegistry::instance().info(counter).kind, DataKind::resource);
  EXPECT_FALSE(DataRegistry::instance().find("NoSuchThing").has_value());
}

namespace other {
struct Pose {
  OHPRL_COMPONENT(Pose);  // same name as ohprl::Pose: must be refused
  int a = 0;
};
}  // namespace other

TEST(DataRegistry, TwoTypesWithOneNameAreRefused) {
  (void)data_id<Pose>();
  EXPECT_THROW(DataRegistry::instance().register_type<other::Pose>(), std::logic_error);
}

}  // namespace
}  // namespace ohprl
