#include "engine/schedule/schedule.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <unordered_map>

namespace ohprl {
namespace {

std::vector<DataId> intersection(const std::vector<DataId>& a, const std::vector<DataId>& b) {
  std::vector<DataId> out;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

// Data on which running `earlier` then `later` must stay ordered: a write on either side.
std::vector<DataId> conflicts(const Declaration& earlier, const Declaration& later) {
  std::vector<DataId> out = intersection(earlier.writes, later.touched());
  for (DataId id : intersection(earlier.reads, later.writes)) out.push_back(id);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

struct ExplicitEdge {
  std::size_t from;
  std::size_t to;
  const OrderConstraint* constraint;
  std::string key;
};

// Finds a cycle among the unplaced systems, through explicit edges and phase order, and throws.
[[noreturn]] void throw_cycle(const std::vector<SystemEntry>& entries,
                              const std::vector<bool>& placed,
                              const std::vector<ExplicitEdge>& explicit_edges) {
  const std::size_t n = entries.size();
  // adjacency with the explicit edge that made each arc (null for phase arcs)
  std::vector<std::vector<std::pair<std::size_t, const ExplicitEdge*>>> next(n);
  for (const ExplicitEdge& e : explicit_edges) {
    if (!placed[e.from] && !placed[e.to]) next[e.from].push_back({e.to, &e});
  }
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) {
      if (!placed[a] && !placed[b] && entries[a].declaration.phase < entries[b].declaration.phase) {
        next[a].push_back({b, nullptr});
      }
    }
  }
  // iterative DFS with colours; the first back edge closes a cycle
  std::vector<int> colour(n, 0);
  std::vector<std::size_t> parent(n, n);
  std::vector<const ExplicitEdge*> via(n, nullptr);
  for (std::size_t root = 0; root < n; ++root) {
    if (placed[root] || colour[root] != 0) continue;
    std::vector<std::pair<std::size_t, std::size_t>> stack{{root, 0}};
    colour[root] = 1;
    while (!stack.empty()) {
      auto& [node, cursor] = stack.back();
      if (cursor == next[node].size()) {
        colour[node] = 2;
        stack.pop_back();
        continue;
      }
      auto [to, edge] = next[node][cursor++];
      if (colour[to] == 0) {
        colour[to] = 1;
        parent[to] = node;
        via[to] = edge;
        stack.push_back({to, 0});
      } else if (colour[to] == 1) {
        // cycle: to -> ... -> node -> to
        std::vector<std::size_t> path{to};
        std::vector<const ExplicitEdge*> edges{edge};
        for (std::size_t at = node; at != to; at = parent[at]) {
          path.push_back(at);
          edges.push_back(via[at]);
        }
        std::reverse(path.begin() + 1, path.end());
        std::string text;
        for (std::size_t p : path) text += entries[p].name + " -> ";
        text += entries[to].name;
        const ExplicitEdge* blame = nullptr;
        for (const ExplicitEdge* e : edges) {
          if (e != nullptr) blame = e;
        }
        // phase order alone is acyclic, so some arc on the cycle is explicit
        throw ConfigError(blame->constraint->mark, blame->key,
                          "cyclic schedule: " + text +
                              " (after/before constraints contradict each other or the phase "
                              "order sense < decide < arbitrate < act < observe < judge < record < "
                              "sample < update < publish)");
      }
    }
  }
  throw ConfigError({}, "systems", "cyclic schedule");
}

// The observe phase again after resets: a twin of every observe-phase entry, ordered after the
// record phase (where resets happen), keeping the order constraints among observe systems.
void add_after_reset_twins(std::vector<SystemEntry>& entries) {
  for (const SystemEntry& e : entries) {
    if (e.after_reset) return;  // already made (a side of a training run, say)
  }
  std::vector<std::string> observers;
  for (const SystemEntry& e : entries) {
    if (e.declaration.phase == Phase::observe) observers.push_back(e.name);
  }
  const auto twin_of = [&](std::vector<OrderConstraint> list) {
    std::vector<OrderConstraint> out;
    for (OrderConstraint& c : list) {
      if (std::find(observers.begin(), observers.end(), c.other) == observers.end()) continue;
      c.other = after_reset_name(c.other);
      out.push_back(std::move(c));
    }
    return out;
  };
  const std::size_t n = entries.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (entries[i].declaration.phase != Phase::observe) continue;
    SystemEntry twin = entries[i];
    twin.name = after_reset_name(twin.name);
    twin.after_reset = true;
    twin.declaration.phase = Phase::after_reset;
    twin.declaration.period = 1;  // whenever a reset happened, whatever the period
    twin.after = twin_of(twin.after);
    twin.before = twin_of(twin.before);
    entries.push_back(std::move(twin));
  }
}

}  // namespace

Schedule::Schedule(std::vector<SystemEntry> entries) {
  add_after_reset_twins(entries);
  const std::size_t n = entries.size();
  for (const SystemEntry& entry : entries) {
    if (entry.declaration.period == 0) {
      throw ConfigError(entry.mark, system_key(entry.name) + ".period",
                        "period must be at least 1 (run every N ticks)");
    }
  }

  std::unordered_map<std::string, std::size_t> index_of;
  for (std::size_t i = 0; i < n; ++i) {
    auto [it, inserted] = index_of.emplace(entries[i].name, i);
    if (!inserted) {
      throw ConfigError(entries[i].mark, system_key(entries[i].name),
                        "duplicate system name '" + entries[i].name + "' (first defined at " +
                            entries[it->second].mark.to_string() + ")");
    }
  }

  std::vector<ExplicitEdge> explicit_edges;
  auto resolve = [&](const SystemEntry& entry, const OrderConstraint& c, const char* field,
                     std::size_t k) {
    auto it = index_of.find(c.other);
    const std::string key = system_key(entry.name) + "." + field + "[" + std::to_string(k) + "]";
    if (it == index_of.end()) {
      throw ConfigError(c.mark, key, "no system named '" + c.other + "' in this pipeline");
    }
    return std::pair<std::size_t, std::string>{it->second, key};
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < entries[i].after.size(); ++k) {
      auto [other, key] = resolve(entries[i], entries[i].after[k], "after", k);
      explicit_edges.push_back({other, i, &entries[i].after[k], key});
    }
    for (std::size_t k = 0; k < entries[i].before.size(); ++k) {
      auto [other, key] = resolve(entries[i], entries[i].before[k], "before", k);
      explicit_edges.push_back({i, other, &entries[i].before[k], key});
    }
  }

  // topological order: among systems whose explicit predecessors are placed and whose phase is
  // the lowest left, take the one declared first
  std::vector<std::size_t> pending_preds(n, 0);
  for (const ExplicitEdge& e : explicit_edges) ++pending_preds[e.to];
  std::vector<bool> placed(n, false);
  std::vector<std::size_t> order;
  order.reserve(n);
  for (std::size_t step = 0; step < n; ++step) {
    Phase lowest = Phase::publish;
    for (std::size_t i = 0; i < n; ++i) {
      if (!placed[i]) lowest = std::min(lowest, entries[i].declaration.phase);
    }
    std::size_t pick = n;
    for (std::size_t i = 0; i < n && pick == n; ++i) {
      if (!placed[i] && pending_preds[i] == 0 && entries[i].declaration.phase == lowest) pick = i;
    }
    if (pick == n) throw_cycle(entries, placed, explicit_edges);
    placed[pick] = true;
    order.push_back(pick);
    for (const ExplicitEdge& e : explicit_edges) {
      if (e.from == pick) --pending_preds[e.to];
    }
  }

  std::vector<std::size_t> position(n);
  for (std::size_t p = 0; p < n; ++p) position[order[p]] = p;
  std::vector<std::vector<bool>> is_explicit(n, std::vector<bool>(n, false));
  for (const ExplicitEdge& e : explicit_edges) is_explicit[position[e.from]][position[e.to]] = true;

  entries_.reserve(n);
  for (std::size_t p = 0; p < n; ++p) entries_.push_back(std::move(entries[order[p]]));

  // all ordering requirements along the execution order, then the transitive reduction
  std::vector<std::vector<DependencyEdge>> incoming(n);
  for (std::size_t q = 0; q < n; ++q) {
    for (std::size_t p = 0; p < q; ++p) {
      DependencyEdge edge{p, q, conflicts(entries_[p].declaration, entries_[q].declaration),
                          is_explicit[p][q],
                          entries_[p].declaration.exclusive || entries_[q].declaration.exclusive};
      if (!edge.data.empty() || edge.explicit_order || edge.exclusive) {
        incoming[q].push_back(std::move(edge));
      }
    }
  }
  reaches_.assign(n, std::vector<bool>(n, false));
  predecessors_.assign(n, {});
  successors_.assign(n, {});
  for (std::size_t q = 0; q < n; ++q) {
    // latest predecessors first: an earlier one already reached through a kept one is implied
    std::sort(incoming[q].begin(), incoming[q].end(),
              [](const DependencyEdge& a, const DependencyEdge& b) { return a.from > b.from; });
    for (DependencyEdge& edge : incoming[q]) {
      const std::size_t p = edge.from;
      if (reaches_[p][q]) continue;
      for (std::size_t a = 0; a < n; ++a) {
        if (reaches_[a][p]) reaches_[a][q] = true;
      }
      reaches_[p][q] = true;
      predecessors_[q].push_back(p);
      successors_[p].push_back(q);
      edges_.push_back(std::move(edge));
    }
    std::sort(predecessors_[q].begin(), predecessors_[q].end());
  }
  for (auto& s : successors_) std::sort(s.begin(), s.end());
  std::sort(edges_.begin(), edges_.end(), [](const DependencyEdge& a, const DependencyEdge& b) {
    return a.from != b.from ? a.from < b.from : a.to < b.to;
  });

  bindings_.reserve(n);
  for (const SystemEntry& entry : entries_) {
    bindings_.emplace_back(entry.name, entry.type, entry.declaration, entry.after_reset);
  }
}

std::size_t Schedule::find(const std::string& name) const {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].name == name) return i;
  }
  return entries_.size();
}

std::vector<DataId> Schedule::data() const {
  std::vector<DataId> all;
  for (const SystemEntry& entry : entries_) {
    for (DataId id : entry.declaration.touched()) all.push_back(id);
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

bool Schedule::may_overlap(std::size_t i, std::size_t j) const {
  return i != j && !reaches_[i][j] && !reaches_[j][i];
}

std::string Schedule::to_dot() const {
  std::ostringstream out;
  out << "digraph schedule {\n  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\"];\n";
  std::map<int, std::vector<std::size_t>> by_phase;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    by_phase[static_cast<int>(entries_[i].declaration.phase)].push_back(i);
  }
  for (const auto& [phase, members] : by_phase) {
    out << "  subgraph cluster_" << to_string(static_cast<Phase>(phase)) << " {\n    label=\""
        << to_string(static_cast<Phase>(phase)) << "\";\n";
    for (std::size_t i : members) {
      const Declaration& d = entries_[i].declaration;
      out << "    s" << i << " [label=\"" << entries_[i].name << "\\n(" << entries_[i].type;
      if (d.period != 1) out << ", every " << d.period;
      out << ")\"" << (d.exclusive ? ", style=bold" : "") << "];\n";
    }
    out << "  }\n";
  }
  const DataRegistry& registry = DataRegistry::instance();
  for (const DependencyEdge& e : edges_) {
    std::string label;
    for (DataId id : e.data) label += (label.empty() ? "" : ", ") + registry.info(id).name;
    if (e.explicit_order) label += label.empty() ? "after" : ", after";
    if (e.exclusive) label += label.empty() ? "exclusive" : ", exclusive";
    out << "  s" << e.from << " -> s" << e.to << " [label=\"" << label << "\"];\n";
  }
  out << "}\n";
  return out.str();
}

}  // namespace ohprl
