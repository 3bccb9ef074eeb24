#include "locale_core/csv_line.h"

namespace locale_core
{
std::vector<std::string> splitCsvLine(const std::string& line)
{
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (char c : line)
  {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
    {
      fields.push_back(field);
      field.clear();
    }
    else if (c != '\r')
      field += c;
  }
  fields.push_back(field);
  return fields;
}
}  // namespace locale_core
