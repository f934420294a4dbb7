#include "engine/core/system_context.h"

#include <gtest/gtest.h>

#include <set>

#include "engine/core/errors.h"
#include "engine/testing/system_harness.h"

namespace ohprl {
namespace {

struct Input {
  OHPRL_COMPONENT(Input);
  int value = 0;
};
struct Output {
  OHPRL_COMPONENT(Output);
  int value = 0;
};
struct Secret {
  OHPRL_COMPONENT(Secret);
  int value = 0;
};
struct Totals {
  OHPRL_RESOURCE(Totals);
  long sum = 0;
};

// Doubles Input into Output and adds up Input in Totals.
class Doubler final : public System {
 public:
  void declare(Declaration& d) const override {
    d.in_phase(Phase::decide).read<Input>().write<Output>().write<Totals>();
  }
  void run(SystemContext& c) const override {
    const auto in = c.read<Input>();
    const auto out = c.write<Output>();
    Totals& totals = c.write<Totals>();
    for (Entity e = 0; e < c.entities(); ++e) {
      out[e].value = 2 * in[e].value;
      totals.sum += in[e].value;
    }
  }
};

enum class Misdeed { write_read_only, read_undeclared, write_undeclared, write_read_only_resource };

class Misbehaving final : public System {
 public:
  explicit Misbehaving(Misdeed misdeed) : misdeed_(misdeed) {}
  void declare(Declaration& d) const override { d.read<Input>().read<Totals>().write<Output>(); }
  void run(SystemContext& c) const override {
    switch (misdeed_) {
      case Misdeed::write_read_only:
        (void)c.write<Input>();
        break;
      case Misdeed::read_undeclared:
        (void)c.read<Secret>();
        break;
      case Misdeed::write_undeclared:
        (void)c.write<Secret>();
        break;
      case Misdeed::write_read_only_resource:
        (void)c.write<Totals>();
        break;
    }
  }

 private:
  Misdeed misdeed_;
};

std::string access_error_of(Misdeed misdeed) {
  testing::SystemHarness h(std::make_shared<Misbehaving>(misdeed), 2, 0, "sneaky");
  try {
    h.run();
  } catch (const AccessError& e) {
    return e.what();
  }
  return "";
}

TEST(SystemContext, DeclaredAccessWorksThroughTheHarness) {
  testing::SystemHarness h(std::make_shared<Doubler>(), 3);
  h.component<Input>(0).value = 1;
  h.component<Input>(1).value = 2;
  h.component<Input>(2).value = 3;
  h.run(2);
  EXPECT_EQ(h.component<Output>(2).value, 6);
  EXPECT_EQ(h.resource<Totals>().sum, 12);  // two ticks of 1 + 2 + 3
  EXPECT_EQ(h.tick(), 2u);
}

TEST(SystemContext, HarnessWorldHoldsOnlyDeclaredData) {
  testing::SystemHarness h(std::make_shared<Doubler>(), 1);
  EXPECT_TRUE(h.world().has<Input>());
  EXPECT_TRUE(h.world().has<Output>());
  EXPECT_TRUE(h.world().has<Totals>());
  EXPECT_FALSE(h.world().has<Secret>());
  EXPECT_EQ(h.world().contents().size(), 3u);
}

TEST(SystemContext, WritingReadOnlyComponentThrowsNamingSystemAndData) {
  const std::string message = access_error_of(Misdeed::write_read_only);
  EXPECT_NE(message.find("system 'sneaky'"), std::string::npos) << message;
  EXPECT_NE(message.find("component 'Input'"), std::string::npos) << message;
  EXPECT_NE(message.find("read-only"), std::string::npos) << message;
}

TEST(SystemContext, ReadingUndeclaredComponentThrows) {
  const std::string message = access_error_of(Misdeed::read_undeclared);
  EXPECT_NE(message.find("reads component 'Secret'"), std::string::npos) << message;
  EXPECT_NE(message.find("does not declare"), std::string::npos) << message;
}

TEST(SystemContext, WritingUndeclaredComponentThrows) {
  const std::string message = access_error_of(Misdeed::write_undeclared);
  EXPECT_NE(message.find("writes component 'Secret'"), std::string::npos) << message;
}

TEST(SystemContext, WritingReadOnlyResourceThrows) {
  const std::string message = access_error_of(Misdeed::write_read_only_resource);
  EXPECT_NE(message.find("resource 'Totals'"), std::string::npos) << message;
  EXPECT_NE(message.find("read-only"), std::string::npos) << message;
}

TEST(SystemContext, RandomStreamsDependOnSeedSystemEntityAndTick) {
  World world(2, 42);
  Declaration d;
  SystemBinding a("a", "t", d), b("b", "t", d);
  auto draw = [&](const SystemBinding& binding, std::uint64_t tick, Entity e) {
    SystemContext c(world, binding, tick, 0, nullptr);
    return c.rng(e).next_u64();
  };
  EXPECT_EQ(draw(a, 5, 0), draw(a, 5, 0));
  std::set<std::uint64_t> distinct = {draw(a, 5, 0), draw(a, 5, 1), draw(a, 6, 0), draw(b, 5, 0)};
  EXPECT_EQ(distinct.size(), 4u);
}

struct Layout {
  OHPRL_RESOURCE(Layout);
  explicit Layout(int n) : size(n) {}
  int size;
};

// Creates Layout in prepare(); may only read it afterwards.
class LayoutMaker final : public System {
 public:
  explicit LayoutMaker(bool write_later) : write_later_(write_later) {}
  void declare(Declaration& d) const override { d.create<Layout>().write<Output>(); }
  void prepare(SystemContext& c) const override { c.emplace<Layout>(3); }
  void run(SystemContext& c) const override {
    c.write<Output>()[0].value = c.read<Layout>().size;
    if (write_later_) c.write<Layout>().size = 4;
  }

 private:
  bool write_later_;
};

TEST(SystemContext, CreatedDataIsWritableInPrepareAndReadOnlyAfterwards) {
  testing::SystemHarness fine(std::make_shared<LayoutMaker>(false), 1);
  fine.run();
  EXPECT_EQ(fine.component<Output>(0).value, 3);
  EXPECT_EQ(fine.declaration().access(data_id<Layout>()), Access::read);
  EXPECT_EQ(fine.declaration().prepare_access(data_id<Layout>()), Access::write);

  testing::SystemHarness sneaky(std::make_shared<LayoutMaker>(true), 1, 0, "maker");
  try {
    sneaky.run();
    FAIL() << "expected an AccessError";
  } catch (const AccessError& e) {
    EXPECT_NE(std::string(e.what()).find("creates in prepare() and may only read afterwards"),
              std::string::npos)
        << e.what();
  }
}

TEST(Declaration, WriteAbsorbsRead) {
  Declaration d;
  d.read<Input>().write<Input>().read<Input>().read<Output>();
  EXPECT_EQ(d.access(data_id<Input>()), Access::write);
  EXPECT_EQ(d.access(data_id<Output>()), Access::read);
  EXPECT_EQ(d.access(data_id<Secret>()), Access::none);
  EXPECT_EQ(d.writes.size(), 1u);
  EXPECT_EQ(d.reads.size(), 1u);
  EXPECT_EQ(d.touched().size(), 2u);
}

}  // namespace
}  // namespace ohprl
