#pragma once
/**
 * @file atomic_file.h
 * @brief Writing a file so that readers see either the old contents or the complete new ones.
 *
 * Data goes to a hidden temporary name in the same directory, is flushed to disk and then renamed
 * over the final name. A crash or a failed write never leaves a half-written file and never
 * destroys the one that was there before.
 */
#include <functional>
#include <string>

namespace locale_core
{
/**
 * Writes `final_path` through `write(tmp_path)`, which returns false if it could not write. The
 * temporary name keeps the final extension, since OpenCV picks the image format from it.
 * @throws std::runtime_error naming `final_path`; the temporary file is removed.
 */
void writeFileAtomically(const std::string& final_path, const std::function<bool(const std::string& tmp_path)>& write);

/// writeFileAtomically() for text already held in memory.
void writeTextFileAtomically(const std::string& final_path, const std::string& text);

}  // namespace locale_core
