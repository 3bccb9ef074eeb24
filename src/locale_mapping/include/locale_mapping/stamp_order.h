/**
 * @file stamp_order.h
 * @brief The order of a sensor's message stamps, free of ROS: duplicates, messages out of order, and
 * the clock jumping back (a bag played again with `rosbag play --loop`, a simulator restarted).
 */
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <string>

namespace locale_mapping
{
class StampOrder
{
public:
  enum class Verdict
  {
    kNew,         ///< later than every stamp of its source so far
    kDuplicate,   ///< the stamp of one of its source's latest messages again: a message delivered twice
    kOutOfOrder,  ///< earlier than its source's latest: late, or reordered on the way
  };

  /// `remembered` latest stamps are kept per source (a frame id) to recognise a duplicate.
  explicit StampOrder(std::size_t remembered = 16) : remembered_(remembered < 1 ? 1 : remembered) {}

  /// Judges a message of `source` stamped `stamp_ns`; a new or out-of-order stamp is remembered.
  Verdict admit(const std::string& source, std::int64_t stamp_ns);

  /// The clock read at `now_ns`: true when it lies before the latest clock read (it jumped back); then
  /// every source's stamps are forgotten, since the stamps to come start again from the earlier time.
  bool clockJumpedBack(std::int64_t now_ns);

  void clear();

private:
  struct Source
  {
    std::deque<std::int64_t> latest;  // oldest first
    std::int64_t newest = 0;
  };
  std::size_t remembered_;
  std::map<std::string, Source> sources_;
  std::int64_t clock_ = 0;
  bool clock_read_ = false;
};

}  // namespace locale_mapping
