// A corridor running east with four doors 5 m apart on its north side, each with its room.
#pragma once

#include "locale_topology/locale_database.h"

inline locale_topology::LocaleDatabase corridorDatabase()
{
  using namespace locale_topology;
  LocaleDatabase db;
  db.name = "test corridor";
  for (int k = 0; k < 4; ++k)
  {
    const std::string n = std::to_string(k);
    db.addLocale(Locale{ "door_" + n, "Door " + n, LocaleType::kDoor, Pose2D{ 5.0 * k, 0.0, 0.0 }, "", {}, 0.0, {} });
    if (k > 0)
      db.relate("door_" + std::to_string(k - 1), "door_" + n, RelationKind::kCorridor);
  }
  for (int k = 0; k < 4; ++k)
  {
    const std::string n = std::to_string(k);
    db.addLocale(Locale{ "room_" + n, "Room " + n, LocaleType::kRoom, Pose2D{}, "door_" + n, {}, 0.0, {} });
  }
  return db;
}
