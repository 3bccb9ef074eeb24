/**
 * @file database_file.h
 * @brief The locale database on disk: a versioned YAML file (format in the package README), written
 * atomically with the previous version kept beside it. ROS-free.
 */
#pragma once

#include <string>

#include "locale_topology/locale_database.h"

namespace locale_topology
{
/**
 * @brief Reads a database file (YAML, format documented in the package README).
 * @throws DatabaseError naming the file and what is wrong: a missing file, bad YAML (with its line),
 * a missing or bad field, a newer format_version, an unknown locale in a relation.
 */
LocaleDatabase loadDatabase(const std::string& path);

/// The file's text. Locales, then relations, in database order.
std::string databaseToYaml(const LocaleDatabase& db);

/**
 * @brief Writes the database atomically. The file it replaces is kept as `path.previous` (one step back
 * is always possible), or, if that file could not be read, set aside as `path.refused` so that a good
 * previous database survives. @throws std::runtime_error naming the file.
 */
void saveDatabase(const LocaleDatabase& db, const std::string& path);

/**
 * @brief The database at `path`, or, if that file cannot be used, the one at `path.previous`.
 * `problem` receives why the first was refused (empty if it was fine); `from_previous` whether the
 * previous file was used. @throws DatabaseError when neither can be read (with both reasons).
 */
LocaleDatabase loadDatabaseOrPrevious(const std::string& path, std::string* problem, bool* from_previous);

}  // namespace locale_topology
