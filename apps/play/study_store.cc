#include "play/study_store.h"

#include <ctime>
#include <iostream>

#include "ltt/run/experiment_config.h"

namespace ltt::play {
namespace {

Manifest PlayManifest(const std::string& version, const std::string& commit) {
  Manifest m;
  m.config_text = StudyStore::ConfigText();
  m.config_hash = HexDigest(m.config_text);
  m.ltt_version = version;
  m.git_commit = commit;
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  m.created_at = buf;
  return m;
}

// "ARM/TRIAL" after the steps prefix: the trial number, or -1 when the name is not one.
int TrialOfArtifact(const std::string& name, std::string& arm) {
  const std::string prefix = kStepsArtifactPrefix;
  if (name.rfind(prefix, 0) != 0) return -1;
  const std::size_t slash = name.rfind('/');
  if (slash == std::string::npos || slash < prefix.size()) return -1;
  arm = name.substr(prefix.size(), slash - prefix.size());
  try {
    return std::stoi(name.substr(slash + 1));
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace

const std::string& StudyStore::ConfigText() {
  static const std::string text =
      "# ltt play: games played in the browser (docs/human-study.md)\n"
      "kind = \"play\"\n"
      "version = 1\n";
  return text;
}

StudyStore::StudyStore(const std::string& path, const std::string& ltt_version,
                       const std::string& commit)
    : path_(path), store_(ResultStore::Open(path, PlayManifest(ltt_version, commit))) {
  // every number in use, failed (abandoned) games and leftover steps included
  for (const TrialRecord& r : store_.Load()) {
    int& next = next_trial_[r.arm];
    next = std::max(next, r.trial + 1);
  }
  for (const std::string& name : store_.ArtifactNames()) {
    std::string arm;
    const int trial = TrialOfArtifact(name, arm);
    if (trial < 0) continue;
    int& next = next_trial_[arm];
    next = std::max(next, trial + 1);
  }
  writer_ = std::thread([this] { Run(); });
}

StudyStore::~StudyStore() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  writer_.join();
}

void StudyStore::Add(GameRecord game) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(game));
  }
  wake_.notify_all();
}

void StudyStore::Flush() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return queue_.empty() && !busy_; });
}

int StudyStore::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

int StudyStore::errors() const {
  std::lock_guard lock(mutex_);
  return errors_;
}

int StudyStore::NextTrial(const std::string& arm) { return next_trial_[arm]++; }

void StudyStore::Write(const GameRecord& game) {
  const int trial = NextTrial(game.condition);
  store_.PutArtifact(StepsArtifactName(game.condition, trial), StepsText(game));
  store_.Put(ToTrialRecord(game, trial));
}

void StudyStore::Run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) {
      if (stopping_) return;
      continue;
    }
    GameRecord game = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    bool ok = true;
    try {
      Write(game);
    } catch (const std::exception& e) {
      ok = false;
      std::cerr << "ltt: error: " << path_ << ": game of " << game.player << " (" << game.condition
                << ") not stored: " << e.what() << "\n";
    }
    lock.lock();
    busy_ = false;
    ++(ok ? written_ : errors_);
    if (queue_.empty()) idle_.notify_all();
  }
}

}  // namespace ltt::play
