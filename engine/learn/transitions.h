// A batch of transitions as the learner's losses take them: one column per transition.
#pragma once

#include "engine/nn/parameters.h"

namespace ohprl::learn {

using nn::Matrix;

template <class T>
struct Transitions {
  Matrix<T> obs;            // S x B
  Matrix<T> action;         // A x B (for preference tuples: the preferred action a_p)
  Matrix<T> reward;         // 1 x B
  Matrix<T> done;           // 1 x B: 1 where the episode terminated (not truncated)
  Matrix<T> next_obs;       // S x B
  Matrix<T> weak_action;    // A x B, preference tuples only: the rejected a_w
  Matrix<T> segment_start;  // 1 x B: 1 on the first step of a takeover segment
  Matrix<T> demo;           // 1 x B: 1 where the row came from a demonstration
  Matrix<T> kind;           // 1 x B: a takeover's kind of correction (TakeoverKind), or 1 x 0
  [[nodiscard]] Eigen::Index size() const { return obs.cols(); }

  /// The columns [begin, begin + n) into `out`, reusing its storage.
  void slice(Eigen::Index begin, Eigen::Index n, Transitions& out) const {
    const auto cut = [&](const Matrix<T>& from, Matrix<T>& to) {
      if (from.size() == 0) {
        to.resize(from.rows(), 0);
      } else {
        to = from.middleCols(begin, n);
      }
    };
    cut(obs, out.obs);
    cut(action, out.action);
    cut(reward, out.reward);
    cut(done, out.done);
    cut(next_obs, out.next_obs);
    cut(weak_action, out.weak_action);
    cut(segment_start, out.segment_start);
    cut(demo, out.demo);
    cut(kind, out.kind);
  }
};

}  // namespace ohprl::learn
