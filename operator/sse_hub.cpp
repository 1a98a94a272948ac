#include "operator/sse_hub.hpp"

#include <algorithm>
#include <chrono>

namespace fsae::op {

bool SseClient::pop_blocking(std::string& out, int timeout_ms) {
  std::unique_lock lock(mutex_);
  cv_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
               [&] { return !queue_.empty() || !open_; });
  if (!open_ || queue_.empty()) return false;
  out = std::move(queue_.front());
  queue_.pop_front();
  return true;
}

bool SseClient::open() const {
  std::lock_guard lock(mutex_);
  return open_;
}

bool SseClient::try_push(const std::string& event) {
  {
    std::lock_guard lock(mutex_);
    if (!open_) return true;
    if (queue_.size() >= capacity_) {
      open_ = false;
      queue_.clear();
    } else {
      queue_.push_back(event);
    }
  }
  cv_.notify_one();
  return open();
}

void SseClient::close() {
  {
    std::lock_guard lock(mutex_);
    open_ = false;
  }
  cv_.notify_all();
}

std::shared_ptr<SseClient> SseHub::add() {
  auto c = std::make_shared<SseClient>(queue_events_);
  std::lock_guard lock(mutex_);
  clients_.push_back(c);
  stats_.clients = clients_.size();
  return c;
}

void SseHub::remove(const std::shared_ptr<SseClient>& c) {
  c->close();
  std::lock_guard lock(mutex_);
  clients_.erase(std::remove(clients_.begin(), clients_.end(), c), clients_.end());
  stats_.clients = clients_.size();
}

void SseHub::publish(const std::string& event) {
  std::lock_guard lock(mutex_);
  ++stats_.events;
  for (auto it = clients_.begin(); it != clients_.end();) {
    if (!(*it)->try_push(event)) {
      ++stats_.dropped;
      it = clients_.erase(it);  // its HTTP thread sees it closed and ends the response
    } else {
      ++it;
    }
  }
  stats_.clients = clients_.size();
}

void SseHub::close_all() {
  std::lock_guard lock(mutex_);
  for (auto& c : clients_) c->close();
  clients_.clear();
  stats_.clients = 0;
}

SseStats SseHub::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

bool SseHub::has_clients() const {
  std::lock_guard lock(mutex_);
  return !clients_.empty();
}

}  // namespace fsae::op
