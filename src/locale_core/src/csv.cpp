#include "locale_core/csv.h"

namespace locale_core
{
std::string csvField(const std::string& text)
{
  if (text.find_first_of(",\"\r\n") == std::string::npos)
    return text;
  std::string out = "\"";
  for (char c : text)
  {
    if (c == '"')
      out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csvRecord(const std::vector<std::string>& fields)
{
  std::string out;
  for (size_t k = 0; k < fields.size(); ++k)
    out += (k ? "," : "") + csvField(fields[k]);
  return out;
}

bool readCsvRecord(std::istream& in, std::vector<std::string>* fields)
{
  fields->clear();
  std::string line;
  if (!std::getline(in, line))
    return false;
  std::string field;
  bool quoted = false;
  for (;;)
  {
    for (size_t i = 0; i < line.size(); ++i)
    {
      const char c = line[i];
      if (quoted)
      {
        if (c != '"')
          field += c;
        else if (i + 1 < line.size() && line[i + 1] == '"')
          field += line[++i];  // a doubled quote
        else
          quoted = false;
      }
      else if (c == '"')
        quoted = true;
      else if (c == ',')
      {
        fields->push_back(field);
        field.clear();
      }
      else if (c != '\r' || i + 1 != line.size())
        field += c;
    }
    if (!quoted || !std::getline(in, line))
      break;
    field += '\n';  // a line break inside a quoted field
  }
  fields->push_back(field);
  return true;
}

}  // namespace locale_core
