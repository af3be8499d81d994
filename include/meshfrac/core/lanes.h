#ifndef meshfrac_core_lanes_h
#define meshfrac_core_lanes_h

#include <cmath>
#include <deal.II/base/template_constraints.h>

namespace meshfrac
{
  namespace internal
  {
    /// The GCC vector of @p width doubles (vector_size cannot depend on a
    /// template argument).
    template <unsigned int width>
    struct LaneVector;

    /// Two doubles: one SSE2 register.
    template <>
    struct LaneVector<2>
    {
      typedef double type __attribute__((vector_size(16)));
    };

    /// Four doubles: one AVX register.
    template <>
    struct LaneVector<4>
    {
      typedef double type __attribute__((vector_size(32)));
    };

    /// Eight doubles: one AVX-512 register.
    template <>
    struct LaneVector<8>
    {
      typedef double type __attribute__((vector_size(64)));
    };
  } // namespace internal



  /**
   * @p width doubles operated on lane by lane: a number type for deal.II's
   * Tensor and SymmetricTensor (Tensor<2, 3, Lanes<8>> holds eight points'
   * tensors) so that one per-point formula written in deal.II's tensor
   * algebra runs on several points at once (doc/explicit.md, "Kernels").
   *
   * Every operation is the IEEE operation of double in each lane (GCC's
   * vector extension; no fused multiply-add, as the library is compiled
   * with -ffp-contract=off): a formula evaluated on Lanes gives in each lane
   * bitwise what it gives on double. In a function compiled for AVX-512
   * (MESHFRAC_KERNEL_CLONES) Lanes<8> is one register; elsewhere the
   * compiler splits it into narrower instructions. @p width is 2, 4 or 8
   * (GCC and Clang).
   */
  template <unsigned int width>
  struct Lanes
  {
    /// The number of lanes.
    static constexpr unsigned int n_lanes = width;

    /// The vector of the lanes.
    using Vector = typename internal::LaneVector<width>::type;

    /// The lanes.
    Vector lanes;

    /// Every lane zero.
    Lanes()
      : lanes{}
    {
    }

    /// Every lane @p value.
    Lanes(const double value)
    {
      for (unsigned int i = 0; i < width; ++i)
        lanes[i] = value;
    }

    /// A vector of lanes.
    explicit Lanes(const Vector &lanes)
      : lanes(lanes)
    {
    }

    /// Lane @p i.
    double
    operator[](const unsigned int i) const
    {
      return lanes[i];
    }

    /// Set lane @p i to @p value.
    void
    set(const unsigned int i, const double value)
    {
      lanes[i] = value;
    }

    /// Lane-wise compound arithmetic.
    Lanes &
    operator+=(const Lanes &other)
    {
      lanes += other.lanes;
      return *this;
    }

    /// @copydoc operator+=
    Lanes &
    operator-=(const Lanes &other)
    {
      lanes -= other.lanes;
      return *this;
    }

    /// @copydoc operator+=
    Lanes &
    operator*=(const Lanes &other)
    {
      lanes *= other.lanes;
      return *this;
    }

    /// @copydoc operator+=
    Lanes &
    operator/=(const Lanes &other)
    {
      lanes /= other.lanes;
      return *this;
    }

    /// Lane-wise arithmetic. Friends found through their Lanes argument,
    /// not templates: a double on either side converts to every lane that
    /// value.
    friend Lanes
    operator+(const Lanes &a, const Lanes &b)
    {
      return Lanes(a.lanes + b.lanes);
    }

    /// @copydoc operator+(const Lanes &, const Lanes &)
    friend Lanes
    operator-(const Lanes &a, const Lanes &b)
    {
      return Lanes(a.lanes - b.lanes);
    }

    /// @copydoc operator+(const Lanes &, const Lanes &)
    friend Lanes
    operator*(const Lanes &a, const Lanes &b)
    {
      return Lanes(a.lanes * b.lanes);
    }

    /// @copydoc operator+(const Lanes &, const Lanes &)
    friend Lanes
    operator/(const Lanes &a, const Lanes &b)
    {
      return Lanes(a.lanes / b.lanes);
    }

    /// Lane-wise negation.
    friend Lanes
    operator-(const Lanes &a)
    {
      return Lanes(-a.lanes);
    }
  };



  /// The square root of each lane (correctly rounded, as std::sqrt).
  template <unsigned int width>
  inline Lanes<width>
  sqrt(const Lanes<width> &a)
  {
    Lanes<width> result;
    for (unsigned int i = 0; i < width; ++i)
      result.set(i, std::sqrt(a[i]));
    return result;
  }
} // namespace meshfrac

namespace dealii
{
  /// Lanes scale deal.II's tensors as a double does.
  template <unsigned int width>
  struct EnableIfScalar<meshfrac::Lanes<width>>
  {
    using type = meshfrac::Lanes<width>;
  };
} // namespace dealii

#endif
