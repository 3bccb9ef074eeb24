// A HIMM grid made, wrapped as an MRPT metric map and its moments taken, through locale_core's and
// locale_features' exported headers and libraries only.
#include <cstdio>

#include "locale_core/himm_metric_map.h"
#include "locale_features/moments.h"

int main()
{
  locale_core::CHimmGridMap map;
  for (int x = 40; x < 60; ++x)
    map.grid().set(locale_core::CellIndex{ x, 50 }, 15);
  const locale_features::Moments m = locale_features::computeMoments(map.grid());
  const auto phi = locale_features::huInvariants(m);
  std::printf("cells %d empty %d mu00 %.1f phi1 %.6f\n", map.grid().width() * map.grid().height(),
              map.isEmpty() ? 1 : 0, m.mu[0][0], phi[0]);
  return map.isEmpty() ? 1 : 0;
}
