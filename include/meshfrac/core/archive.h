#ifndef meshfrac_core_archive_h
#define meshfrac_core_archive_h

#include <cstdint>
#include <deal.II/base/bounding_box.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace meshfrac
{
  /**
   * A binary archive of a run's state, for checkpoints (doc/architecture.md,
   * "Checkpoint and restart"). Each class with state has one member
   * `void serialize(Archive &archive)` that passes its members to the
   * archive with `archive & member`; the same function writes them (an
   * archive on an output stream) and reads them back (on an input stream),
   * so that saving and loading cannot drift apart. Values of trivially
   * copyable types are stored as their bytes (the checkpoint is for the same
   * build on the same machine); vectors, strings and optionals with their
   * size first; a deal.II distributed vector as its locally owned entries.
   * Sections (section()) name the parts, so that a checkpoint that does not
   * match the code fails with the name of the first part that differs. A
   * read past the end or a mismatch throws an InputError.
   */
  class Archive
  {
  public:
    /// An archive that writes to @p out.
    explicit Archive(std::ostream &out);

    /// An archive that reads from @p in.
    explicit Archive(std::istream &in);

    /// Whether this archive reads (loads) values.
    bool
    loading() const
    {
      return in != nullptr;
    }

    /// Write or read @p size bytes at @p data.
    void
    raw(void *data, std::size_t size);

    /// Write the section name @p name, or read one and check that it is
    /// @p name.
    void
    section(const std::string &name);

    /// A value of a trivially copyable type, as its bytes.
    template <typename T>
    std::enable_if_t<std::is_trivially_copyable_v<T>, Archive &>
    operator&(T &value)
    {
      raw(&value, sizeof(T));
      return *this;
    }

    /// A vector: its size, then its elements.
    template <typename T>
    Archive &
    operator&(std::vector<T> &vector)
    {
      std::uint64_t size = vector.size();
      *this        &size;
      if (loading())
        vector.resize(size);
      if constexpr (std::is_trivially_copyable_v<T>)
        {
          if (size > 0)
            raw(vector.data(), size * sizeof(T));
        }
      else
        for (T &element : vector)
          *this &element;
      return *this;
    }

    /// A vector of bools, one byte each.
    Archive &
    operator&(std::vector<bool> &vector);

    /// A string: its size, then its characters.
    Archive &
    operator&(std::string &text);

    /// A pair.
    template <typename T1, typename T2>
    Archive &
    operator&(std::pair<T1, T2> &pair)
    {
      return *this & pair.first & pair.second;
    }

    /// An optional: whether it holds a value, then the value.
    template <typename T>
    Archive &
    operator&(std::optional<T> &optional)
    {
      bool   has_value = optional.has_value();
      *this &has_value;
      if (loading())
        {
          if (has_value)
            optional.emplace();
          else
            optional.reset();
        }
      if (has_value)
        *this &*optional;
      return *this;
    }

    /// A bounding box, as its two corners.
    template <int dim>
    Archive &
    operator&(dealii::BoundingBox<dim> &box)
    {
      auto   corners = box.get_boundary_points();
      *this &corners.first &corners.second;
      if (loading())
        box = dealii::BoundingBox<dim>(corners);
      return *this;
    }

    /// The locally owned entries of a distributed vector (the ghosts are
    /// not stored: update them after loading).
    Archive &
    operator&(dealii::LinearAlgebra::distributed::Vector<double> &vector);

    /// Any other class, through its member serialize().
    template <typename T>
    std::enable_if_t<!std::is_trivially_copyable_v<T>, Archive &>
    operator&(T &object)
    {
      object.serialize(*this);
      return *this;
    }

  private:
    std::ostream *out = nullptr;
    std::istream *in  = nullptr;
  };
} // namespace meshfrac

#endif
