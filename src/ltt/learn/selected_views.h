// An environment seen through some of its feature views, in a chosen order: view i of the
// wrapper is view `order[i]` of the inner one. For domains whose environment always offers
// all its views (the gridworld's table and coords), so that a student's view is view 0 as
// the teaching code expects; everything else is passed through.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/learn/environment.h"

namespace ltt {

class SelectedViews final : public Environment {
 public:
  SelectedViews(std::unique_ptr<Environment> inner, std::vector<std::string> views)
      : inner_(std::move(inner)), names_(std::move(views)) {
    for (const std::string& v : names_) {
      const int index = inner_->ViewIndex(v);
      if (index < 0) throw Error("no feature view '" + v + "'");
      order_.push_back(index);
    }
  }
  int ViewIndex(const std::string& name) const override {
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == name) return static_cast<int>(i);
    return -1;
  }
  int ViewSize(int view) const override { return inner_->ViewSize(Inner(view)); }
  void Reset(std::uint64_t episode_seed) override { inner_->Reset(episode_seed); }
  bool terminal() const override { return inner_->terminal(); }
  void Observe(int view, Observation& out) override { inner_->Observe(Inner(view), out); }
  double Step(int action_id) override { return inner_->Step(action_id); }
  double episode_return() const override { return inner_->episode_return(); }
  int episode_steps() const override { return inner_->episode_steps(); }
  std::string DescribeState() const override { return inner_->DescribeState(); }
  std::string FeatureName(int view, int i) const override {
    return inner_->FeatureName(Inner(view), i);
  }
  bool truncated() const override { return inner_->truncated(); }
  bool bootstraps_at_truncation() const override { return inner_->bootstraps_at_truncation(); }
  std::string SaveState() const override { return inner_->SaveState(); }
  void LoadState(std::string_view text, std::uint64_t episode_seed) override {
    inner_->LoadState(text, episode_seed);
  }

  Environment& inner() { return *inner_; }

 private:
  int Inner(int view) const { return order_[static_cast<std::size_t>(view)]; }
  std::unique_ptr<Environment> inner_;
  std::vector<std::string> names_;
  std::vector<int> order_;
};

}  // namespace ltt
