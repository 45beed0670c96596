// The tangent graph of a maze for a disc of radius r (internal to mazes/; cspace.hpp explains the method).
//
// Its nodes are points (starts, sample points), tangent points on the circles a shortest path may wrap around, and
// targets. A target is a sink standing for its touch region: every free centre position within the touch radius of
// the target. The edges into a sink have length 0 and leave from the points where a path first enters the region:
//  - the end of a straight piece toward the target, cut where it comes within the touch radius (the piece leaves a
//    start, or a circle along the tangent through the target), and
//  - the corners of the region, where the touch circle meets the boundary of a grown wall or of the shrunk arena.
// A shortest path to a disc ends on its circle, either heading for its centre or at a corner, so these are enough
// for the exact geodesic to the region. A sink is never passed through: Dijkstra stops at it unless it is the source,
// and a corner joins a region to the circles, never one circle to another.
#pragma once

#include "mazes/maze.hpp"

#include <vector>

namespace evonav::mazes {

class TangentGraph {
 public:
  static constexpr double kEps = 1e-7;  // cm: a path may touch a grown obstacle, not enter it

  TangentGraph(const Maze& maze, double radius);

  // Whether the centre may be at p, and move along the straight piece p-q.
  bool free_point(Vec2 p) const;
  bool free_piece(Vec2 p, Vec2 q) const;
  // Distance from p to the nearest wall, box, disc or border side (not grown).
  double clearance(Vec2 p) const;
  // How many points ((i + 0.5) * width / nx, (j + 0.5) * height / ny), 0 <= i < nx, 0 <= j < ny, free_point takes:
  // its answers, counted row by row from each shape's blocked stretch of the row, with free_point itself for the
  // points near a stretch's ends and the rows that only graze a shape.
  long free_grid_points(int nx, int ny) const;

  // A point that every circle is joined to by its tangents (in build).
  int add_point(Vec2 p);
  // A target with its touch region (a sink). Its arrivals are made in build.
  int add_target(Vec2 t, double touch);
  // Every tangent and arc; each point joined straight to each target where the piece is free.
  void build();

  // Shortest distances from `source`, with each node's predecessor and the sweep of the arc that reached it.
  void dijkstra(int source, std::vector<double>& dist, std::vector<int>& from, std::vector<double>& sweep) const;

  struct Node {
    Vec2 p;
    int wrap = -1;  // the circle the node lies on; -1 for a free point
    double angle = 0.0;
    bool sink = false;
    bool corner = false;  // a corner of a touch region: left only toward its sink, or away from it when entered from it
  };
  struct Wrap {
    Vec2 c;
    double rho = 0.0;
    std::vector<int> nodes;
  };
  const Node& node(int i) const { return nodes_[i]; }
  const Wrap& wrap(int w) const { return wraps_[w]; }

 private:
  struct Grown {
    enum Kind { segment, box, disc } kind;
    Segment s{};
    Box b{};
    Vec2 c{};
    double reach = 0.0;
    Vec2 lo{}, hi{};  // bounding box of the grown shape
    double distance(Vec2 p) const;
    double distance(const Segment& t) const;
    // distance(p) < limit, decided on the squared distance where that is clear by far more than the rounding of
    // either, else by distance(p) itself: always distance's answer, without its hypot for most points.
    bool closer_than(Vec2 p, double limit) const;
  };
  struct Edge {
    int to = 0;
    double length = 0.0;
    double sweep = 0.0;  // signed turn of an arc (radians); 0 for a straight piece
  };

  bool in_border(Vec2 p) const;
  void grow(Grown g);
  void add_wrap(Vec2 c, double rho);
  int add_node(Node n);
  int add_on(int w, double angle);
  void join(int a, int b);
  void join_sink(int a, int sink);
  void try_piece(int from_node, int w, double angle);
  void try_piece(int w, double aw, int v, double av);
  void point_tangents(int p, int w);
  void circle_tangents(int w, int v);
  void arcs(int w);
  // A straight piece from node a toward target t, cut at the touch circle.
  void arrive(int a, int t);
  void target_arrivals(int t, int w);
  std::vector<Vec2> crossings(Vec2 c, double rho) const;
  std::vector<Vec2> touch_corners(Vec2 t, double touch) const;
  bool free_between_on(int w, const std::vector<double>& cuts, double lo, double hi) const;

  const Maze& maze_;
  double r_;
  std::vector<Grown> grown_;
  // free_point's index: for each cell of a kBucketCm grid over the arena, the grown shapes whose bounding boxes meet
  // it, so that a point is tested against those near it only (the same answer as testing every one).
  int bucket_nx_ = 0, bucket_ny_ = 0;
  std::vector<std::vector<int>> buckets_;
  void index_shapes();
  int bucket_x(double x) const;
  int bucket_y(double y) const;
  std::vector<Wrap> wraps_;
  std::vector<Node> nodes_;
  std::vector<std::vector<Edge>> edges_;
  std::vector<int> points_;                    // nodes that get tangents to every circle
  std::vector<std::pair<int, double>> targets_;  // sink node, touch radius
};

}  // namespace evonav::mazes
