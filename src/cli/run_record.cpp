#include "run_record.h"

#include <cstdio>

namespace holes3d::cli {

nlohmann::ordered_json run_json_head(const Run_record& record)
{
  nlohmann::ordered_json json;
  json["command"] = record.command;
  json["cloud"] = record.cloud;
  if (!record.out.empty())
    json["out"] = record.out;
  json["points"] = record.points;
  return json;
}

nlohmann::ordered_json seconds_json(const Stage_seconds& seconds)
{
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  for (const auto& [stage, duration] : seconds)
    json[stage] = duration;
  return json;
}

std::string seconds_text(const Stage_seconds& seconds)
{
  std::string text;
  for (const auto& [stage, duration] : seconds) {
    char value[32];
    std::snprintf(value, sizeof value, "%.3f", duration);
    text += (text.empty() ? "" : ", ") + stage + " " + value + " s";
  }
  return text;
}

nlohmann::ordered_json betti_json(const std::optional<std::size_t>& betti)
{
  return betti ? nlohmann::ordered_json(*betti) : nlohmann::ordered_json(nullptr);
}

std::string json_line(const nlohmann::ordered_json& json)
{
  return json.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

} // namespace holes3d::cli
