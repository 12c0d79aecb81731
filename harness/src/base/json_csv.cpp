#include "base/json_csv.hpp"

#include <map>
#include <utility>

namespace clusterlab {
namespace {

using nlohmann::json;

void flatten(const json& value, const std::string& name, std::vector<std::pair<std::string, std::string>>& cells)
{
  if(value.is_object())
  {
    for(auto it = value.begin(); it != value.end(); ++it)
    {
      std::string inner = name;  // appended, not "a" + "." + "b": GCC 12 warns wrongly (-Wrestrict)
      if(!inner.empty())
        inner.append(1, '.');
      flatten(it.value(), inner.append(it.key()), cells);
    }
    return;
  }
  std::string text;
  if(value.is_array())
    for(const json& item : value)
    {
      if(!text.empty())
        text.append(1, ';');
      text.append(item.is_string() ? item.get<std::string>() : item.dump());
    }
  else if(value.is_string())
    text = value.get<std::string>();
  else if(!value.is_null())
    text = value.dump();
  cells.emplace_back(name, text);
}

std::string csvCell(const std::string& text)
{
  if(text.find_first_of(",\"\n") == std::string::npos)
    return text;
  std::string quoted(1, '"');
  for(char c : text)
    quoted.append(c == '"' ? 2 : 1, c);
  return quoted.append(1, '"');
}

}  // namespace

std::string recordsCsv(const std::vector<json>& records)
{
  std::vector<std::string>                                      columns{"scene", "method"};
  std::map<std::string, size_t>                                 column{{"scene", 0}, {"method", 1}};
  std::vector<std::vector<std::pair<std::string, std::string>>> rows;
  for(const json& record : records)
  {
    rows.emplace_back();
    flatten(record, "", rows.back());
    for(const auto& [name, text] : rows.back())
      if(column.emplace(name, columns.size()).second)
        columns.push_back(name);
  }
  std::string csv;
  for(size_t c = 0; c < columns.size(); ++c)
    csv.append(c ? "," : "").append(csvCell(columns[c]));
  csv.append(1, '\n');
  for(const auto& row : rows)
  {
    std::vector<std::string> cells(columns.size());
    for(const auto& [name, text] : row)
      cells[column[name]] = text;
    for(size_t c = 0; c < cells.size(); ++c)
      csv.append(c ? "," : "").append(csvCell(cells[c]));
    csv.append(1, '\n');
  }
  return csv;
}

}  // namespace clusterlab
