#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>
#include <meshfrac/core/json_summary.h>
#include <sstream>
#include <stdexcept>

namespace meshfrac
{
  namespace
  {
    std::string
    number(const double value)
    {
      if (!std::isfinite(value))
        return "null";
      std::ostringstream out;
      out << std::setprecision(std::numeric_limits<double>::max_digits10)
          << value;
      return out.str();
    }

    std::string
    quoted(const std::string &text)
    {
      std::string result = "\"";
      for (const char c : text)
        {
          if (c == '"' || c == '\\')
            result += '\\';
          result += c;
        }
      return result + "\"";
    }
  } // namespace



  void
  JsonSummary::set_raw(const std::string &key, const std::string &json_value)
  {
    for (auto &entry : entries)
      if (entry.first == key)
        {
          entry.second = json_value;
          return;
        }
    entries.emplace_back(key, json_value);
  }



  void
  JsonSummary::append(const JsonSummary &other)
  {
    for (const auto &[key, json_value] : other.entries)
      set_raw(key, json_value);
  }



  void
  JsonSummary::set(const std::string &key, const double value)
  {
    set_raw(key, number(value));
  }



  void
  JsonSummary::set(const std::string &key, const std::vector<double> &values)
  {
    std::string json = "[";
    for (unsigned int k = 0; k < values.size(); ++k)
      json += (k > 0 ? ", " : "") + number(values[k]);
    set_raw(key, json + "]");
  }



  void
  JsonSummary::set(const std::string &key, const std::int64_t value)
  {
    set_raw(key, std::to_string(value));
  }



  void
  JsonSummary::set(const std::string &key, const unsigned int value)
  {
    set_raw(key, std::to_string(value));
  }



  void
  JsonSummary::set(const std::string &key, const std::string &value)
  {
    set_raw(key, quoted(value));
  }



  void
  JsonSummary::set(const std::string &key, const char *value)
  {
    set_raw(key, quoted(value));
  }



  void
  JsonSummary::set_bool(const std::string &key, const bool value)
  {
    set_raw(key, value ? "true" : "false");
  }



  void
  JsonSummary::set(const std::string                                 &key,
                   const std::vector<std::pair<std::string, double>> &values)
  {
    std::string object = "{";
    for (unsigned int i = 0; i < values.size(); ++i)
      object += (i > 0 ? ", " : "") + quoted(values[i].first) + ": " +
                number(values[i].second);
    set_raw(key, object + "}");
  }



  std::string
  JsonSummary::to_string() const
  {
    std::string text = "{\n";
    for (unsigned int i = 0; i < entries.size(); ++i)
      text += "  " + quoted(entries[i].first) + ": " + entries[i].second +
              (i + 1 < entries.size() ? ",\n" : "\n");
    return text + "}\n";
  }



  void
  JsonSummary::write(const std::string &filename) const
  {
    const std::string temporary = filename + ".part";
    {
      std::ofstream out(temporary);
      out << to_string();
      if (!out)
        throw std::runtime_error("cannot write '" + temporary + "'");
    }
    if (std::rename(temporary.c_str(), filename.c_str()) != 0)
      throw std::runtime_error("cannot rename '" + temporary + "' to '" +
                               filename + "'");
  }
} // namespace meshfrac
