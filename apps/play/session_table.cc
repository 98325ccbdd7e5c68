#include "play/session_table.h"

#include <fmt/core.h>

#include <random>
#include <vector>

namespace ltt::play {

SessionTable::SessionTable(std::shared_ptr<const PlayConfig> config, TableOptions options,
                           StudyStore* store)
    : config_(std::move(config)), options_(options), store_(store) {
  // ids are the only key to a game: drawn from the system's entropy, not from --seed
  std::random_device device;
  id_state_ = (std::uint64_t{device()} << 32) ^ device();
}

SessionTable::~SessionTable() { AbandonAll("server stopped"); }

std::string SessionTable::NewId() {
  // two 64-bit draws of a SplitMix stream seeded from the system: 32 hex digits
  return fmt::format("{:016x}{:016x}", SplitMix64(id_state_), SplitMix64(id_state_));
}

std::optional<std::string> SessionTable::Create(const std::string& player) {
  std::lock_guard lock(mutex_);
  if (static_cast<int>(slots_.size()) >= options_.max_sessions)
    std::erase_if(slots_, [](const auto& entry) { return entry.second->recorded.load(); });
  if (static_cast<int>(slots_.size()) >= options_.max_sessions) return std::nullopt;
  // game k of the server has seed DeriveSeed(--seed, k): the same sequence of games for
  // every run, so players of a study can meet the same ghosts
  const std::uint64_t game_seed =
      DeriveSeed(config_->seed, static_cast<std::uint64_t>(started_), 16);
  auto slot = std::make_shared<Slot>();
  slot->session =
      std::make_unique<PlaySession>(config_, game_seed, player.empty() ? config_->player : player);
  slot->last_seen = Clock::now();
  std::string id = NewId();
  while (slots_.count(id)) id = NewId();
  slots_[id] = std::move(slot);
  ++started_;
  return id;
}

bool SessionTable::With(const std::string& id, const std::function<void(PlaySession&)>& f) {
  std::shared_ptr<Slot> slot;
  {
    std::lock_guard lock(mutex_);
    const auto it = slots_.find(id);
    if (it == slots_.end()) return false;
    slot = it->second;
  }
  std::lock_guard lock(slot->mutex);
  slot->last_seen = Clock::now();
  f(*slot->session);
  RecordIfOver(*slot);
  return true;
}

void SessionTable::RecordIfOver(Slot& slot) {
  if (slot.recorded || !slot.session->over()) return;
  slot.recorded = true;
  {
    std::lock_guard lock(mutex_);
    ++ended_;
  }
  if (!store_) return;
  GameRecord record = slot.session->TakeRecord();
  record.step_ms = options_.step_ms;
  store_->Add(std::move(record));
}

bool SessionTable::Remove(const std::string& id, const std::string& why) {
  std::shared_ptr<Slot> slot;
  {
    std::lock_guard lock(mutex_);
    const auto it = slots_.find(id);
    if (it == slots_.end()) return false;
    slot = it->second;
    slots_.erase(it);
  }
  std::lock_guard lock(slot->mutex);
  slot->session->Abandon(why);
  RecordIfOver(*slot);
  return true;
}

int SessionTable::Tick() {
  std::vector<std::shared_ptr<Slot>> slots;
  {
    std::lock_guard lock(mutex_);
    slots.reserve(slots_.size());
    for (const auto& [id, slot] : slots_) slots.push_back(slot);
  }
  int stepped = 0;
  for (const auto& slot : slots) {
    std::lock_guard lock(slot->mutex);
    if (slot->session->Step()) ++stepped;
    RecordIfOver(*slot);
  }
  return stepped;
}

int SessionTable::ExpireIdle(Clock::time_point now) {
  const auto limit = std::chrono::duration<double>(options_.idle_seconds);
  std::vector<std::string> ids;
  std::vector<std::shared_ptr<Slot>> slots;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, slot] : slots_) {
      ids.push_back(id);
      slots.push_back(slot);
    }
  }
  // a slot's lock is never taken under the table's (RecordIfOver takes them the other way)
  std::vector<std::string> idle;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    std::lock_guard slot_lock(slots[i]->mutex);
    if (now - slots[i]->last_seen > limit) idle.push_back(ids[i]);
  }
  int removed = 0;
  for (const std::string& id : idle) removed += Remove(id, "idle") ? 1 : 0;
  return removed;
}

void SessionTable::AbandonAll(const std::string& why) {
  std::vector<std::string> ids;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, slot] : slots_) ids.push_back(id);
  }
  for (const std::string& id : ids) Remove(id, why);
}

int SessionTable::size() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(slots_.size());
}

long SessionTable::games_started() const {
  std::lock_guard lock(mutex_);
  return started_;
}

long SessionTable::games_ended() const {
  std::lock_guard lock(mutex_);
  return ended_;
}

}  // namespace ltt::play
