/**
 * @file locale_database.h
 * @brief The locale database: the locales a robot has learned and the topological graph they form
 * (thesis sections 2.2 and 2.3). ROS-free.
 *
 * A locale is a door (the region around a doorway) or a room. Its frame has its origin at the doorway
 * midpoint and its y axis into the room; a room uses the frame of the door it is entered through.
 * Frames are poses in the building frame the robot explored in (its `odom` at training time).
 * Relations: doors along one corridor are adjacent, with a coarse direction (east, north, west, south of
 * the building frame, REP-103: x east, y north); a room is entered through its door.
 */
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "locale_core/pose2d.h"

namespace locale_topology
{
enum class LocaleType
{
  kDoor,
  kRoom,
};

std::string toString(LocaleType type);
/// @throws std::invalid_argument unless "door" or "room".
LocaleType localeTypeOf(const std::string& name);

using locale_core::Pose2D;

struct Locale
{
  std::string id;    ///< unique, e.g. door_d312 (the dataset's locale_id)
  std::string name;  ///< for people, e.g. "EB 312 door"
  LocaleType type = LocaleType::kDoor;
  Pose2D frame;       ///< the locale frame in the building frame
  std::string entered_through;  ///< a room: the door whose frame it uses (empty for a door)
  std::vector<std::string> patterns;  ///< its training map sets (dataset-relative paths)
  double rejection_distance = 0.0;    ///< learned: a map set farther than this from every pattern is not it
  /// Learned: the route (x, y in the locale frame, m) a training run drove to map it, start first; a
  /// robot maps the locale again along it (its maps then resemble the patterns). Empty: none known.
  std::vector<std::pair<double, double>> route;
};

enum class RelationKind
{
  kCorridor,        ///< two doors along one corridor, `to` lies `direction` of `from`
  kEnteredThrough,  ///< `from` (a room) is entered through `to` (a door)
};

std::string toString(RelationKind kind);
/// @throws std::invalid_argument unless "corridor" or "entered_through".
RelationKind relationKindOf(const std::string& name);

struct Relation
{
  std::string from, to;
  RelationKind kind = RelationKind::kCorridor;
  /// corridor: where `to` lies along the corridor from `from` (east, north, west or south): the
  /// displacement between the frames projected on `from`'s x axis, which runs along the wall; else empty
  std::string direction;
  double distance = 0.0;  ///< m between the frames' origins
};

/// The compass direction of the vector (dx, dy) in the building frame: east, north, west or south.
std::string compassDirection(double dx, double dy);

/// A locale id the database does not hold.
class UnknownLocale : public std::invalid_argument
{
public:
  explicit UnknownLocale(const std::string& id);
};

/// A database file that cannot be used: missing, corrupt, of a newer format, or inconsistent.
class DatabaseError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

class LocaleDatabase
{
public:
  static constexpr int kFormatVersion = 1;

  std::string name;  ///< the building's

  /// @throws std::invalid_argument for an empty or duplicate id, or a room entered through an unknown door.
  void addLocale(Locale locale);
  /// Removes the locale and every relation it takes part in (and rooms entered through a removed door
  /// lose that door). @throws UnknownLocale
  void removeLocale(const std::string& id);
  /// @throws UnknownLocale, std::invalid_argument for an empty name
  void renameLocale(const std::string& id, const std::string& new_name);
  /// New training patterns and rejection distance. @throws UnknownLocale
  /// @throws std::invalid_argument for an unknown id or a non-finite coordinate.
  void setRoute(const std::string& id, std::vector<std::pair<double, double>> route);
  void retrainLocale(const std::string& id, std::vector<std::string> patterns, double rejection_distance);

  /**
   * @brief Relates two locales; the direction and distance come from their frames. A room entered
   * through a door also gets that door as `entered_through` and its frame. Relating the same pair
   * again replaces the relation. @throws UnknownLocale, std::invalid_argument for a kind that does not
   * fit the types (corridor: two doors; entered through: a room and a door) or a locale with itself.
   */
  void relate(const std::string& from, const std::string& to, RelationKind kind);

  bool contains(const std::string& id) const { return index_.count(id) > 0; }
  /// @throws UnknownLocale
  const Locale& locale(const std::string& id) const;
  /// Locales in the order they were added: the order of beliefs and likelihoods.
  const std::vector<Locale>& locales() const { return locales_; }
  int indexOf(const std::string& id) const;  ///< @throws UnknownLocale
  const std::vector<Relation>& relations() const { return relations_; }
  /// Ids of the locales related to `id` either way.
  std::vector<std::string> neighbours(const std::string& id) const;
  /// The room entered through a door, or "" if none.
  std::string roomOf(const std::string& door) const;

private:
  void reindex();
  std::vector<Locale> locales_;
  std::vector<Relation> relations_;
  std::map<std::string, int> index_;
};

/**
 * @brief Corridor relations where nothing says which doors follow each other (a building taught or cut from a
 * log, without a world): the doors joined by the shortest tree over their positions (Prim's minimum spanning
 * tree), a straight corridor's doors each to the next along it, a branching one's along its branches.
 * Returns pairs of indices into `positions` (x, y), each with the lower index first, in the order added.
 */
std::vector<std::pair<int, int>> nearestDoorTree(const std::vector<std::pair<double, double>>& positions);

}  // namespace locale_topology
