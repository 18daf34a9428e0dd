#pragma once
// The replies to the most recent requests, by (client id, request id), so
// that a command re-sent after a lost reply is answered again instead of
// being executed twice (a second Step would advance the run twice).
#include <cstdint>
#include <list>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "smps/v1/service.pb.h"

namespace smps::service {

class ReplyCache {
 public:
  explicit ReplyCache(std::size_t capacity = 4096) : capacity_(capacity) {}

  std::optional<v1::Reply> find(const std::string& client_id, std::uint64_t request_id) const {
    auto it = index_.find({client_id, request_id});
    if (it == index_.end()) return std::nullopt;
    return it->second->second;
  }

  void remember(const v1::Reply& reply) {
    Key key{reply.client_id(), reply.request_id()};
    if (index_.count(key)) return;
    order_.emplace_back(key, reply);
    index_[key] = std::prev(order_.end());
    while (order_.size() > capacity_) {
      index_.erase(order_.front().first);
      order_.pop_front();
    }
  }

  std::size_t size() const { return order_.size(); }

 private:
  using Key = std::pair<std::string, std::uint64_t>;
  std::size_t capacity_;
  std::list<std::pair<Key, v1::Reply>> order_;  // oldest first
  std::map<Key, std::list<std::pair<Key, v1::Reply>>::iterator> index_;
};

}  // namespace smps::service
