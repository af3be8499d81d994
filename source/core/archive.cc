#include <meshfrac/core/archive.h>
#include <meshfrac/core/input_error.h>

namespace meshfrac
{
  Archive::Archive(std::ostream &out)
    : out(&out)
  {
  }



  Archive::Archive(std::istream &in)
    : in(&in)
  {
  }



  void
  Archive::raw(void *data, const std::size_t size)
  {
    if (loading())
      {
        in->read(static_cast<char *>(data), size);
        require_input(static_cast<bool>(*in),
                      "the checkpoint ends early (an incomplete or damaged "
                      "file)");
      }
    else
      out->write(static_cast<const char *>(data), size);
  }



  void
  Archive::section(const std::string &name)
  {
    std::string stored = name;
    *this      &stored;
    require_input(stored == name,
                  "the checkpoint does not match this version of meshfrac "
                  "(expected its part '" +
                    name + "', found '" + stored.substr(0, 40) + "')");
  }



  Archive &
  Archive::operator&(std::vector<bool> &vector)
  {
    std::vector<char> bytes(vector.begin(), vector.end());
    *this            &bytes;
    if (loading())
      vector.assign(bytes.begin(), bytes.end());
    return *this;
  }



  Archive &
  Archive::operator&(std::string &text)
  {
    std::uint64_t size = text.size();
    *this        &size;
    require_input(!loading() || size < (std::uint64_t(1) << 32),
                  "the checkpoint is damaged (a string of " +
                    std::to_string(size) + " bytes)");
    if (loading())
      text.resize(size);
    if (size > 0)
      raw(text.data(), size);
    return *this;
  }



  Archive &
  Archive::operator&(dealii::LinearAlgebra::distributed::Vector<double> &vector)
  {
    std::uint64_t size = vector.locally_owned_size();
    *this        &size;
    require_input(size == vector.locally_owned_size(),
                  "the checkpoint holds " + std::to_string(size) +
                    " entries of a vector that has " +
                    std::to_string(vector.locally_owned_size()) +
                    " on this rank (another mesh or partition)");
    if (size > 0)
      raw(vector.get_values(), size * sizeof(double));
    return *this;
  }
} // namespace meshfrac
