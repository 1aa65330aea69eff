#include "stages.h"

#include <iostream>

#include <unistd.h>

namespace holes3d::cli {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

Stages::Stages(Stage_seconds& seconds, bool quiet)
    : seconds_(seconds), verbose_(!quiet && ::isatty(STDERR_FILENO)), start_(Clock::now()),
      stage_start_(start_)
{
}

void Stages::begin(const std::string& name, const std::string& description)
{
  show(description);
  name_ = name;
  stage_start_ = Clock::now();
}

void Stages::end()
{
  seconds_.emplace_back(name_, seconds_since(stage_start_));
}

void Stages::show(const std::string& description) const
{
  if (verbose_)
    std::cerr << "holes3d: " << description << "..." << std::endl;
}

double Stages::elapsed() const
{
  return seconds_since(start_);
}

void Stages::finish()
{
  seconds_.emplace_back("total", elapsed());
}

} // namespace holes3d::cli
