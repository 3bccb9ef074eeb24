#include "locale_mapping/stamp_order.h"

#include <algorithm>

namespace locale_mapping
{
StampOrder::Verdict StampOrder::admit(const std::string& source, std::int64_t stamp_ns)
{
  Source& s = sources_[source];
  if (std::find(s.latest.begin(), s.latest.end(), stamp_ns) != s.latest.end())
    return Verdict::kDuplicate;
  const bool first = s.latest.empty();
  const Verdict verdict = !first && stamp_ns < s.newest ? Verdict::kOutOfOrder : Verdict::kNew;
  s.latest.push_back(stamp_ns);
  if (s.latest.size() > remembered_)
    s.latest.pop_front();
  if (first || stamp_ns > s.newest)
    s.newest = stamp_ns;
  return verdict;
}

bool StampOrder::clockJumpedBack(std::int64_t now_ns)
{
  const bool back = clock_read_ && now_ns < clock_;
  if (back)
    sources_.clear();
  clock_ = now_ns;
  clock_read_ = true;
  return back;
}

void StampOrder::clear()
{
  sources_.clear();
  clock_read_ = false;
}

}  // namespace locale_mapping
