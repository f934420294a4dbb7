#include "engine/schedule/schedule.h"

#include <gtest/gtest.h>

#include "tests/engine/schedule/schedule_helpers.h"

namespace ohprl::testing {
namespace {

using Names = std::vector<std::string>;

bool has_edge(const Schedule& s, const std::string& from, const std::string& to) {
  const std::size_t f = s.find(from), t = s.find(to);
  for (std::size_t p : s.predecessors(t)) {
    if (p == f) return true;
  }
  return false;
}

TEST(Schedule, OrdersByPhaseThenDeclaration) {
  const Schedule s = make_schedule(
      {sys("record", Phase::record, {}, {"Synth0"}), sys("sense_a", Phase::sense, {}, {"Synth1"}),
       sys("act", Phase::act, {}, {"Synth2"}), sys("sense_b", Phase::sense, {}, {"Synth3"})});
  EXPECT_EQ(order_of(s), (Names{"sense_a", "sense_b", "act", "record"}));
}

TEST(Schedule, WriteThenReadIsAnEdge) {
  const Schedule s = make_schedule({sys("writer", Phase::sense, {}, {"Synth0"}),
                                    sys("reader", Phase::decide, {"Synth0"}, {"Synth1"})});
  EXPECT_TRUE(has_edge(s, "writer", "reader"));
  EXPECT_FALSE(s.may_overlap(0, 1));
}

TEST(Schedule, ReadThenWriteIsAnEdge) {
  const Schedule s = make_schedule({sys("reader", Phase::sense, {"Synth0"}, {"Synth1"}),
                                    sys("writer", Phase::decide, {}, {"Synth0"})});
  EXPECT_TRUE(has_edge(s, "reader", "writer"));
}

TEST(Schedule, WriteThenWriteIsAnEdge) {
  const Schedule s = make_schedule({sys("first", Phase::sense, {}, {"SynthResource0"}),
                                    sys("second", Phase::sense, {}, {"SynthResource0"})});
  EXPECT_TRUE(has_edge(s, "first", "second"));
}

TEST(Schedule, ReadersOfTheSameDataAreUnordered) {
  const Schedule s = make_schedule({sys("writer", Phase::sense, {}, {"Synth0"}),
                                    sys("reader_a", Phase::decide, {"Synth0"}, {"Synth1"}),
                                    sys("reader_b", Phase::decide, {"Synth0"}, {"Synth2"}),
                                    sys("join", Phase::act, {"Synth1", "Synth2"}, {"Synth3"})});
  EXPECT_TRUE(s.may_overlap(s.find("reader_a"), s.find("reader_b")));
  EXPECT_TRUE(has_edge(s, "writer", "reader_a"));
  EXPECT_TRUE(has_edge(s, "writer", "reader_b"));
  EXPECT_TRUE(has_edge(s, "reader_a", "join"));
  EXPECT_TRUE(has_edge(s, "reader_b", "join"));
  EXPECT_EQ(s.edges().size(), 4u);
}

TEST(Schedule, DifferentPhasesWithoutSharedDataMayOverlap) {
  const Schedule s = make_schedule(
      {sys("sense", Phase::sense, {}, {"Synth0"}), sys("record", Phase::record, {}, {"Synth1"})});
  EXPECT_TRUE(s.may_overlap(0, 1));
  EXPECT_TRUE(s.edges().empty());
}

TEST(Schedule, ImpliedEdgesAreRemoved) {
  // a -> b -> c and a -> c on Synth0: the direct a -> c edge is implied
  const Schedule s = make_schedule({sys("a", Phase::sense, {}, {"Synth0", "Synth1"}),
                                    sys("b", Phase::decide, {"Synth1"}, {"Synth2"}),
                                    sys("c", Phase::act, {"Synth0", "Synth2"}, {"Synth3"})});
  EXPECT_TRUE(has_edge(s, "a", "b"));
  EXPECT_TRUE(has_edge(s, "b", "c"));
  EXPECT_FALSE(has_edge(s, "a", "c"));
  EXPECT_FALSE(s.may_overlap(0, 2));
}

TEST(Schedule, ExclusiveSystemIsOrderedAgainstEveryone) {
  const Schedule s =
      make_schedule({sys("a", Phase::sense, {}, {"Synth0"}), sys("b", Phase::sense, {}, {"Synth1"}),
                     sys("alone", Phase::decide, {}, {"Synth2"}, true),
                     sys("c", Phase::act, {}, {"Synth3"}), sys("d", Phase::act, {}, {"Synth4"})});
  const std::size_t alone = s.find("alone");
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i != alone) {
      EXPECT_FALSE(s.may_overlap(i, alone)) << s.entry(i).name;
    }
  }
  EXPECT_TRUE(s.may_overlap(s.find("a"), s.find("b")));
  EXPECT_TRUE(s.may_overlap(s.find("c"), s.find("d")));
}

TEST(Schedule, AfterAndBeforeReorderWithinAPhase) {
  SystemSpec a = sys("a", Phase::decide, {}, {"Synth0"});
  SystemSpec b = sys("b", Phase::decide, {}, {"Synth1"});
  SystemSpec c = sys("c", Phase::decide, {}, {"Synth2"});
  a.after = {"c"};
  b.before = {"c"};
  const Schedule s = make_schedule({a, b, c});
  EXPECT_EQ(order_of(s), (Names{"b", "c", "a"}));
  EXPECT_TRUE(has_edge(s, "b", "c"));
  EXPECT_TRUE(has_edge(s, "c", "a"));
}

TEST(Schedule, CycleOfAfterConstraintsIsAConfigErrorNamingTheCycle) {
  SystemSpec a = sys("a", Phase::decide, {}, {"Synth0"});
  SystemSpec b = sys("b", Phase::decide, {}, {"Synth1"});
  a.after = {"b"};
  b.after = {"a"};
  try {
    (void)make_schedule({a, b});
    FAIL() << "expected a cycle";
  } catch (const ConfigError& e) {
    EXPECT_NE(e.message().find("cyclic schedule"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("a -> b -> a"), std::string::npos) << e.what();
    EXPECT_EQ(e.mark().line, 2);
    EXPECT_EQ(e.mark().column, 3);
  }
}

TEST(Schedule, AfterAgainstThePhaseOrderIsACycle) {
  SystemSpec early = sys("early", Phase::sense, {}, {"Synth0"});
  SystemSpec late = sys("late", Phase::record, {}, {"Synth1"});
  early.after = {"late"};
  EXPECT_THROW((void)make_schedule({early, late}), ConfigError);
}

TEST(Schedule, UnknownNameInAfterIsAConfigError) {
  SystemSpec a = sys("a", Phase::decide, {}, {"Synth0"});
  a.after = {"ghost"};
  try {
    (void)make_schedule({a});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "systems[a].after[0]");
    EXPECT_NE(e.message().find("'ghost'"), std::string::npos);
  }
}

TEST(Schedule, DuplicateNamesAreAConfigError) {
  EXPECT_THROW((void)make_schedule({sys("same", Phase::sense, {}, {"Synth0"}),
                                    sys("same", Phase::act, {}, {"Synth1"})}),
               ConfigError);
}

TEST(Schedule, DotNamesSystemsAndTheDataOnEdges) {
  const Schedule s = make_schedule({sys("writer", Phase::sense, {}, {"Synth0"}),
                                    sys("reader", Phase::decide, {"Synth0"}, {"Synth1"})});
  const std::string dot = s.to_dot();
  EXPECT_NE(dot.find("digraph schedule"), std::string::npos);
  EXPECT_NE(dot.find("s0 -> s1 [label=\"Synth0\"]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("cluster_sense"), std::string::npos);
}

}  // namespace
}  // namespace ohprl::testing
