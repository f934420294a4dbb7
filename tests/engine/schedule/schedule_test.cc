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

TEST(Schedule, ACreatorIsNotOrderedAgainstReadersOfWhatItCreated) {
  std::vector<SystemEntry> entries;
  entries.push_back(synthetic_entry(sys("loader", Phase::act, {}, {"Synth0"})));
  entries.back().declaration.create(synthetic_data_id("SynthResource3"));
  entries.push_back(synthetic_entry(sys("user", Phase::sense, {"SynthResource3"}, {"Synth1"})));
  const Schedule s(std::move(entries));
  EXPECT_TRUE(s.may_overlap(0, 1));
  EXPECT_TRUE(s.edges().empty());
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
    // the constraint that closes the cycle: b's after[0]
    EXPECT_EQ(e.mark().file, "b");
    EXPECT_EQ(e.mark().line, 10);
    EXPECT_EQ(e.key(), "systems[b].after[0]");
  }
}

TEST(Schedule, AfterAgainstThePhaseOrderIsACycle) {
  SystemSpec early = sys("early", Phase::sense, {}, {"Synth0"});
  SystemSpec late = sys("late", Phase::record, {}, {"Synth1"});
  early.after = {"late"};
  try {
    (void)make_schedule({early, late});
    FAIL() << "expected a cycle";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "systems[early].after[0]");
    EXPECT_NE(e.message().find("cyclic schedule: early -> late -> early"), std::string::npos)
        << e.what();
  }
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
  try {
    (void)make_schedule(
        {sys("same", Phase::sense, {}, {"Synth0"}), sys("same", Phase::act, {}, {"Synth1"})});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "systems[same]");
    EXPECT_NE(e.message().find("duplicate system name"), std::string::npos);
  }
}

TEST(Schedule, PeriodZeroIsAConfigError) {
  SystemSpec never = sys("never", Phase::sense, {}, {"Synth0"});
  never.period = 0;
  try {
    (void)make_schedule({never});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "systems[never].period");
  }
}

// Conflicts as the rule states them, without the schedule's code.
bool conflict(const Declaration& a, const Declaration& b) {
  if (a.exclusive || b.exclusive) return true;
  for (DataId id : a.touched()) {
    const Access x = a.access(id), y = b.access(id);
    if (y != Access::none && (x == Access::write || y == Access::write)) return true;
  }
  return false;
}

TEST(Schedule, RandomPipelinesOrderExactlyTheConflictingPairs) {
  for (std::uint64_t seed = 100; seed < 160; ++seed) {
    const Schedule s = make_schedule(random_pipeline(seed, 14));
    const std::size_t n = s.size();
    // reachability by brute force over the kept edges
    std::vector<std::vector<bool>> path(n, std::vector<bool>(n, false));
    for (std::size_t i = n; i-- > 0;) {
      for (std::size_t j : s.successors(i)) {
        ASSERT_LT(i, j) << "edges follow the execution order";
        path[i][j] = true;
        for (std::size_t k = 0; k < n; ++k) {
          if (path[j][k]) path[i][k] = true;
        }
      }
    }
    // the closure of the conflict relation along the order, by brute force
    std::vector<std::vector<bool>> ordered(n, std::vector<bool>(n, false));
    for (std::size_t j = 0; j < n; ++j) {
      for (std::size_t i = j; i-- > 0;) {
        bool via = conflict(s.entry(i).declaration, s.entry(j).declaration);
        for (std::size_t k = i + 1; k < j && !via; ++k) via = ordered[i][k] && ordered[k][j];
        ordered[i][j] = via;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) {
        EXPECT_LE(s.entry(i - 1).declaration.phase, s.entry(i).declaration.phase);
      }
      for (std::size_t j = i + 1; j < n; ++j) {
        // every conflicting pair is ordered, and only chains of conflicts order anything
        EXPECT_EQ(path[i][j], ordered[i][j])
            << "seed " << seed << ": " << s.entry(i).name << ", " << s.entry(j).name;
        EXPECT_EQ(s.may_overlap(i, j), !ordered[i][j]);
        if (conflict(s.entry(i).declaration, s.entry(j).declaration)) {
          EXPECT_TRUE(path[i][j]);
        }
      }
      // no kept edge is implied by another path (the reduction is minimal)
      for (std::size_t j : s.successors(i)) {
        for (std::size_t k : s.successors(i)) {
          if (k != j) {
            EXPECT_FALSE(path[k][j]) << "edge " << i << "->" << j << " is implied via " << k;
          }
        }
      }
    }
  }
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
