#ifndef meshfrac_core_json_summary_h
#define meshfrac_core_json_summary_h

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace meshfrac
{
  /**
   * A flat JSON object with keys in insertion order, for summary.json files.
   * Values are numbers, strings, booleans or one level of nested numeric
   * objects (e.g. the area of each boundary). Doubles are written with 17
   * significant digits so that nothing is lost.
   */
  class JsonSummary
  {
  public:
    /// Set a floating-point value.
    void
    set(const std::string &key, double value);
    /// Set an integer value.
    void
    set(const std::string &key, std::int64_t value);
    /// Set an integer value.
    void
    set(const std::string &key, unsigned int value);
    /// Set a string value.
    void
    set(const std::string &key, const std::string &value);
    /// Set a string value.
    void
    set(const std::string &key, const char *value);
    /// Set a boolean value.
    void
    set_bool(const std::string &key, bool value);
    /// Set an array of floating-point values.
    void
    set(const std::string &key, const std::vector<double> &values);
    /// Set a nested object of named numbers.
    void
    set(const std::string                                 &key,
        const std::vector<std::pair<std::string, double>> &values);

    /// Set every key of @p other, in its order (replacing equal keys).
    void
    append(const JsonSummary &other);

    /// The JSON text.
    std::string
    to_string() const;

    /**
     * Write the object to @p filename: first to a temporary file that is
     * then renamed, so that a reader never sees a half-written summary.
     */
    void
    write(const std::string &filename) const;

  private:
    void
    set_raw(const std::string &key, const std::string &json_value);

    std::vector<std::pair<std::string, std::string>> entries;
  };
} // namespace meshfrac

#endif
