// Early stopping on a validation loss (mujoco-pipeline.md §3.6): a lower loss is stored and
// resets the counter, a strictly greater one increments it, an equal one changes nothing; stop
// once the counter reaches the patience.
#pragma once

#include <limits>

namespace ndrl::train {

// Patience of the ODE round of outer epoch i (0-based in the authors' code; the paper's
// 1-based i gives one less): max(15 - i, 3).
inline int ode_patience(int epoch, bool one_based = false) {
  const int i = one_based ? epoch + 1 : epoch;
  return i < 12 ? 15 - i : 3;
}

class EarlyStopper {
 public:
  explicit EarlyStopper(int patience) : patience_(patience) {}
  // Returns true when training should stop after this epoch's validation loss.
  bool update(double val_loss) {
    if (val_loss < best_) {
      best_ = val_loss;
      counter_ = 0;
      improved_ = true;
    } else {
      improved_ = false;
      if (val_loss > best_) ++counter_;
    }
    return counter_ >= patience_;
  }
  bool improved() const { return improved_; }  // the last update set a new best
  double best() const { return best_; }
  int counter() const { return counter_; }
  // A resumed fit puts back the state it saved.
  void restore(double best, int counter, bool improved) {
    best_ = best;
    counter_ = counter;
    improved_ = improved;
  }

 private:
  int patience_;
  int counter_ = 0;
  double best_ = std::numeric_limits<double>::infinity();
  bool improved_ = false;
};

}  // namespace ndrl::train
