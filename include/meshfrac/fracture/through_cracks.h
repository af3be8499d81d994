#ifndef meshfrac_fracture_through_cracks_h
#define meshfrac_fracture_through_cracks_h

#include <array>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <meshfrac/core/archive.h>
#include <meshfrac/fracture/mid_surface.h>
#include <vector>

namespace meshfrac
{
  namespace Fracture
  {
    /**
     * The through cracks of a thin wall as paths on its mid-surface, with
     * their tips (doc/theory.md section 4.9): the geometry and the
     * bookkeeping of the crack-tip model, the same on every rank (all
     * decisions come from gathered data).
     *
     * A crack starts as a seed, a segment with a tip at each end, and grows
     * by segments of the segment length from its tips; a tip may turn and
     * may split in two. Each tip keeps its path (the polyline from the far
     * end of its crack to the tip), so that the faces behind it can be read
     * over any distance. A tip whose new segment meets another crack ends
     * on it and is joined (inactive for good); so is one that leaves the
     * body. Every segment cuts the wall through its thickness
     * (MidSurface::cut()).
     */
    class ThroughCracks
    {
    public:
      /// A crack tip.
      struct Tip
      {
        /// The tip's position on the mid-surface.
        dealii::Point<3> position;
        /// The tip's unit direction (tangent to the mid-surface).
        dealii::Tensor<1, 3> direction;
        /// The direction of the crack when the tip was born.
        dealii::Tensor<1, 3> initial_direction;
        /// The path from the far end of the crack to the tip.
        std::vector<dealii::Point<3>> path;
        /// False once the tip has joined another crack or left the body.
        bool active = true;
        /** @var last_advance
         * When the tip advanced last (when it was born if never) [s]. */
        /** @var previous_advance
         * The last_advance before the last advance [s]. */
        /// When the tip was born [s].
        double born = 0, last_advance = 0, previous_advance = 0;
        /// The arc length the tip has grown [m].
        double grown = 0;
        /// The largest angle between its direction and the initial one
        /// [rad].
        double largest_turn = 0;

        /// Write or read the tip (a checkpoint).
        void
        serialize(Archive &archive)
        {
          archive &position &direction &initial_direction &path &active &born
            &last_advance &previous_advance &grown &largest_turn;
        }
      };

      /// A segment of crack: it cuts the wall between two surface points.
      struct Segment
      {
        /** @var b
         * The end at which the segment stops (an advanced tip's new
         * position). */
        /// The end at which the segment starts.
        dealii::Point<3> a, b;
        /// When it was cut [s].
        double time = 0;
      };

      /**
       * Cracks on @p surface, growing by @p segment_length; a new segment
       * that passes within @p join_distance of another crack ends on it.
       */
      ThroughCracks(const MidSurface &surface,
                    double            segment_length,
                    double            join_distance);

      /// The mid-surface on which the cracks run.
      const MidSurface &
      surface() const
      {
        return mid_surface;
      }

      /// The length of a segment [m].
      double
      segment_length() const
      {
        return length;
      }

      /**
       * Start a crack along the surface polyline @p points (projected to
       * the surface) at @p time, with a tip at its last point and, if
       * @p both_ends, one at its first. Returns the new segments.
       */
      std::vector<Segment>
      add_crack(const std::vector<dealii::Point<3>> &points,
                bool                                 both_ends,
                double                               time);

      /// A seed of one segment length centred on the surface point nearest
      /// to @p x, along the tangent @p direction, with two tips.
      std::vector<Segment>
      add_seed(const dealii::Point<3>     &x,
               const dealii::Tensor<1, 3> &direction,
               double                      time);

      /// All tips so far, active or not (a branch appends its second tip).
      const std::vector<Tip> &
      tips() const
      {
        return all_tips;
      }

      /// Every segment so far, in the order they were cut.
      const std::vector<Segment> &
      segments() const
      {
        return all_segments;
      }

      /// A point of a tip's path behind the tip and the path's unit
      /// direction (towards the tip) there.
      struct PathPoint
      {
        /// The point of the path.
        dealii::Point<3> point;
        /// The path's unit direction there, towards the tip.
        dealii::Tensor<1, 3> direction;
      };

      /**
       * The points of tip @p tip's path at the arc lengths @p distances
       * behind it (past the far end of the path: its extension by the first
       * segment's direction).
       */
      std::vector<PathPoint>
      behind(unsigned int tip, const std::vector<double> &distances) const;

      /**
       * Advance tip @p tip by a segment turned by @p angle from its
       * direction (about the surface normal) at @p time: the tip moves, its
       * direction turns, and it joins a crack that the segment meets
       * (ending on it). Returns the new segment.
       */
      Segment
      advance(unsigned int tip, double angle, double time);

      /**
       * Split tip @p tip into two tips whose first segments are turned by
       * @p angle -+ @p half_angle from its direction, at @p time (the
       * second tip is appended). Returns the new segments.
       */
      std::vector<Segment>
      branch(unsigned int tip, double angle, double half_angle, double time);

      /// Make tip @p tip inactive (it left the body).
      void
      deactivate(unsigned int tip);

      /// The distance from the surface point nearest to @p x to the nearest
      /// segment [m] (infinite without cracks).
      double
      distance_to_cracks(const dealii::Point<3> &x) const;

      /// Write or read the state (a checkpoint).
      void
      serialize(Archive &archive);

    private:
      /// The surface coordinates (u, v) of a surface point: in-plane
      /// coordinates, or (x, R phi) on the cylinder.
      std::array<double, 2>
      coordinates(const dealii::Point<3> &x) const;

      /// Where the new segment @p a -- @p b first meets a crack (not one
      /// that starts or ends at @p a), as the fraction of its length (1 if
      /// only its end lies within the join distance of one), or a value
      /// above 1 if it meets none.
      double
      first_contact(const dealii::Point<3> &a, const dealii::Point<3> &b) const;

      /// Append the segment @p a -- @p b at @p time.
      Segment
      add_segment(const dealii::Point<3> &a,
                  const dealii::Point<3> &b,
                  double                  time);

      MidSurface           mid_surface;
      const double         length;
      const double         join_distance;
      std::vector<Tip>     all_tips;
      std::vector<Segment> all_segments;
      /// In-plane axes of a plane surface.
      dealii::Tensor<1, 3> axis_u, axis_v;
    };
  } // namespace Fracture
} // namespace meshfrac

#endif
