// The geometry layer: Workspace, RoadmapParams, Roadmap, build_roadmap,
// compute_costs. Arrays cross as numpy copies; the GIL is released around
// roadmap building and cost computation.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <string>
#include <vector>

#include "bindings/Bind.h"
#include "common/Error.h"
#include "geometry/CostMatrixBuilder.h"
#include "geometry/GridReach.h"
#include "geometry/RoadmapBuilder.h"
#include "geometry/RoadmapCheck.h"

namespace py = pybind11;

namespace missionplan::bindings {

namespace {

using namespace missionplan::geometry;

Point2 toPoint(const py::handle& h, const std::string& field) {
    py::sequence s;
    try {
        s = py::reinterpret_borrow<py::sequence>(h);
        if (!py::isinstance<py::sequence>(h) && !py::isinstance<py::array>(h)) throw py::type_error("");
        if (py::len(s) != 2) throw py::type_error("");
        return {s[0].cast<double>(), s[1].cast<double>()};
    } catch (const py::error_already_set&) {
        throw InputError(field, "expected a point (x, y)");
    } catch (const py::cast_error&) {
        throw InputError(field, "expected a point (x, y)");
    } catch (const py::type_error&) {
        throw InputError(field, "expected a point (x, y)");
    }
}

std::vector<Point2> toPoints(const py::handle& h, const std::string& field) {
    std::vector<Point2> out;
    std::size_t i = 0;
    for (const py::handle item : py::iter(h)) out.push_back(toPoint(item, field + "[" + std::to_string(i++) + "]"));
    return out;
}

OccupancyGrid toGrid(const py::array& grid, double resolution, const py::handle& origin) {
    if (grid.ndim() != 2) throw InputError("grid", "expected a 2-D array (rows, cols)");
    // Any numeric or bool dtype: non-zero means occupied.
    auto cells = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(
        py::module_::import("numpy").attr("not_equal")(grid, 0));
    if (!cells) throw InputError("grid", "expected a numeric array");
    const auto rows = static_cast<int>(cells.shape(0)), cols = static_cast<int>(cells.shape(1));
    std::vector<std::uint8_t> data(cells.data(), cells.data() + cells.size());
    return OccupancyGrid(std::move(data), rows, cols, resolution, toPoint(origin, "origin"));
}

py::array_t<double> pointsArray(const std::vector<Point2>& pts) {
    py::array_t<double> a({static_cast<py::ssize_t>(pts.size()), static_cast<py::ssize_t>(2)});
    auto r = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < pts.size(); ++i) {
        r(static_cast<py::ssize_t>(i), 0) = pts[i].x;
        r(static_cast<py::ssize_t>(i), 1) = pts[i].y;
    }
    return a;
}

// Rectangles as an (N, 4) array: xmin, ymin, xmax, ymax.
py::array_t<double> rectArray(const std::vector<Rect>& rects) {
    py::array_t<double> a({static_cast<py::ssize_t>(rects.size()), static_cast<py::ssize_t>(4)});
    auto r = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < rects.size(); ++i) {
        const auto k = static_cast<py::ssize_t>(i);
        r(k, 0) = rects[i].xmin;
        r(k, 1) = rects[i].ymin;
        r(k, 2) = rects[i].xmax;
        r(k, 3) = rects[i].ymax;
    }
    return a;
}

py::array_t<double> vectorArray(const std::vector<double>& v) {
    return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::array_t<bool> boolArray(const std::vector<bool>& v, py::ssize_t rows, py::ssize_t cols) {
    py::array_t<bool> a = cols > 0 ? py::array_t<bool>({rows, cols}) : py::array_t<bool>(rows);
    bool* p = a.mutable_data();
    for (std::size_t i = 0; i < v.size(); ++i) p[i] = v[i];
    return a;
}

// Sites as a dict {name: (x, y)} or a sequence of (name, (x, y)) pairs.
std::vector<NamedPoint> toSites(const py::handle& h) {
    std::vector<NamedPoint> out;
    if (py::isinstance<py::dict>(h)) {
        for (auto [k, v] : py::reinterpret_borrow<py::dict>(h)) {
            const std::string name = py::str(k);
            out.push_back({name, toPoint(v, "sites[" + name + "]")});
        }
        return out;
    }
    std::size_t i = 0;
    for (const py::handle item : py::iter(h)) {
        const std::string field = "sites[" + std::to_string(i++) + "]";
        py::tuple pair;
        try {
            pair = py::tuple(py::reinterpret_borrow<py::object>(item));
        } catch (const py::error_already_set&) {
            throw InputError(field, "expected a (name, (x, y)) pair");
        }
        if (pair.size() != 2 || !py::isinstance<py::str>(pair[0]))
            throw InputError(field, "expected a (name, (x, y)) pair");
        const std::string name = pair[0].cast<std::string>();
        out.push_back({name, toPoint(pair[1], "sites[" + name + "]")});
    }
    return out;
}

py::dict statsDict(const RoadmapStats& s) {
    py::dict d;
    d["sampled_milestones"] = s.sampledMilestones;
    d["expansion_milestones"] = s.expansionMilestones;
    d["bridge_edges"] = s.bridgeEdges;
    d["expansion_rounds"] = s.expansionRounds;
    d["build_seconds"] = s.buildSeconds;
    d["unconnected"] = s.unconnected;
    return d;
}

// The Workspace class: map bounds, obstacles, keep-outs and the robot disc.
void bindWorkspace(py::module_& m) {
    py::class_<Workspace>(m, "Workspace",
                          "The robot's 2-D world: map bounds, a disc robot, static obstacles (FCL) and keep-out "
                          "regions. Grid cell (i, j) covers x in [ox + j*res, ox + (j+1)*res), y in [oy + i*res, "
                          "...): row 0 is at the bottom (flip images first).")
        .def(py::init([](const py::handle& bounds, double robotRadius) {
                 std::vector<double> b;
                 try {
                     b = bounds.cast<std::vector<double>>();
                 } catch (const py::cast_error&) {}
                 if (b.size() != 4) throw InputError("bounds", "expected (xmin, ymin, xmax, ymax)");
                 return std::make_unique<Workspace>(Rect{b[0], b[1], b[2], b[3]}, robotRadius);
             }),
             py::arg("bounds"), py::arg("robot_radius"), "bounds = (xmin, ymin, xmax, ymax), metres.")
        .def(
            "add_occupancy_grid",
            [](Workspace& ws, const py::array& grid, double resolution, const py::handle& origin) {
                return ws.addOccupancyGrid(toGrid(grid, resolution, origin));
            },
            py::arg("grid"), py::arg("resolution"), py::arg("origin") = py::make_tuple(0.0, 0.0),
            "Occupied (non-zero) cells of a (rows, cols) array, row 0 at the bottom, as merged boxes; pass "
            "unknown cells as occupied. Returns the number of boxes.")
        .def(
            "add_box",
            [](Workspace& ws, double xmin, double ymin, double xmax, double ymax) {
                ws.addBox({xmin, ymin, xmax, ymax});
            },
            py::arg("xmin"), py::arg("ymin"), py::arg("xmax"), py::arg("ymax"))
        .def(
            "add_polygon",
            [](Workspace& ws, const py::handle& points) { return ws.addPolygon(toPoints(points, "polygon")); },
            py::arg("points"), "A simple polygon [(x, y), ...]; returns the number of convex pieces.")
        .def(
            "add_keepout_disc",
            [](Workspace& ws, const py::handle& center, double radius) {
                ws.addKeepoutDisc(toPoint(center, "center"), radius);
            },
            py::arg("center"), py::arg("radius"), "A disc the robot's centre must not enter.")
        .def(
            "add_keepout_grid",
            [](Workspace& ws, const py::array& grid, double resolution, const py::handle& origin) {
                ws.addKeepoutGrid(toGrid(grid, resolution, origin));
            },
            py::arg("grid"), py::arg("resolution"), py::arg("origin") = py::make_tuple(0.0, 0.0),
            "Marked (non-zero) cells the robot's centre must not enter (e.g. a Nav2 keepout mask).")
        .def(
            "is_valid",
            [](const Workspace& ws, double x, double y) {
                return ws.isValid({x, y});
            },
            py::arg("x"), py::arg("y"), "The robot's disc at (x, y) is inside the bounds and touches no obstacle.")
        .def(
            "clearance",
            [](const Workspace& ws, double x, double y) {
                return ws.clearance({x, y});
            },
            py::arg("x"), py::arg("y"), "Distance to the nearest obstacle (0 inside one, inf if none).")
        .def(
            "motion_valid",
            [](const Workspace& ws, const py::handle& a, const py::handle& b) {
                return ws.motionValid(toPoint(a, "a"), toPoint(b, "b"));
            },
            py::arg("a"), py::arg("b"), "The disc can drive straight from a to b.")
        .def(
            "in_keepout",
            [](const Workspace& ws, double x, double y) {
                return ws.keepout().contains({x, y});
            },
            py::arg("x"), py::arg("y"))
        .def(
            "segments_enter_keepout",
            [](const Workspace& ws, const py::handle& a, const py::handle& b, const py::handle& discs) {
                const std::vector<Point2> from = toPoints(a, "a"), to = toPoints(b, "b");
                if (from.size() != to.size()) throw InputError("b", "expected as many points as a");
                // The workspace's regions plus the caller's discs (e.g. avoided sites).
                KeepoutRegions regions = ws.keepout();
                std::size_t i = 0;
                for (const py::handle d : py::iter(discs)) {
                    const std::string field = "discs[" + std::to_string(i++) + "]";
                    std::vector<double> v;
                    try {
                        v = d.cast<std::vector<double>>();
                    } catch (const py::cast_error&) {}
                    if (v.size() != 3) throw InputError(field, "expected (x, y, radius)");
                    regions.addDisc({v[0], v[1]}, v[2]);
                }
                std::vector<bool> enters(from.size());
                {
                    py::gil_scoped_release release;
                    for (std::size_t k = 0; k < from.size(); ++k) enters[k] = regions.segmentEnters(from[k], to[k]);
                }
                return boolArray(enters, static_cast<py::ssize_t>(enters.size()), 0);
            },
            py::arg("a"), py::arg("b"), py::arg("discs") = py::tuple(),
            "For segments a[k] -> b[k] ((M, 2) each): whether each enters a keep-out region of the "
            "workspace or one of the extra discs [(x, y, radius), ...] (bool array (M,)).")
        .def_property_readonly("bounds",
                               [](const Workspace& ws) {
                                   const Rect& b = ws.bounds();
                                   return py::make_tuple(b.xmin, b.ymin, b.xmax, b.ymax);
                               })
        .def_property_readonly(
            "keepout_rects", [](const Workspace& ws) { return rectArray(ws.keepout().rects()); },
            "The keep-out regions' rectangles (K, 4: xmin, ymin, xmax, ymax), the mask's cells merged.")
        .def_property_readonly(
            "keepout_discs",
            [](const Workspace& ws) {
                const auto& discs = ws.keepout().discs();
                py::array_t<double> a({static_cast<py::ssize_t>(discs.size()), static_cast<py::ssize_t>(3)});
                auto r = a.mutable_unchecked<2>();
                for (std::size_t i = 0; i < discs.size(); ++i) {
                    const auto k = static_cast<py::ssize_t>(i);
                    r(k, 0) = discs[i].center.x;
                    r(k, 1) = discs[i].center.y;
                    r(k, 2) = discs[i].radius;
                }
                return a;
            },
            "The keep-out discs added with add_keepout_disc (K, 3: x, y, radius).")
        .def_property_readonly("robot_radius", &Workspace::robotRadius)
        .def_property_readonly("num_obstacle_shapes", &Workspace::numObstacleShapes)
        .def_property_readonly("obstacle_boxes", [](const Workspace& ws) { return rectArray(ws.obstacleBoxes()); });
}

void bindRoadmapParams(py::module_& m) {
    py::class_<RoadmapParams>(m, "RoadmapParams", "Settings of the roadmap build (OMPL PRM, mixture sampler).")
        .def(py::init([](int milestones, int kNeighbors, bool star, double uniformWeight, double bridgeWeight,
                         double gaussianWeight, double obstacleWeight, double samplerStddev, int samplerAttempts,
                         int expansionMilestones, int expansionStep, int bridgeAttempts, std::uint32_t seed) {
                 RoadmapParams p;
                 p.milestones = milestones;
                 p.kNeighbors = kNeighbors;
                 p.star = star;
                 p.uniformWeight = uniformWeight;
                 p.bridgeWeight = bridgeWeight;
                 p.gaussianWeight = gaussianWeight;
                 p.obstacleWeight = obstacleWeight;
                 p.samplerStdDev = samplerStddev;
                 p.samplerAttempts = samplerAttempts;
                 p.expansionMilestones = expansionMilestones;
                 p.expansionStep = expansionStep;
                 p.bridgeAttempts = bridgeAttempts;
                 p.seed = seed;
                 p.validate();
                 return p;
             }),
             py::kw_only(), py::arg("milestones") = 1000, py::arg("k_neighbors") = 10, py::arg("star") = false,
             py::arg("uniform_weight") = 0.5, py::arg("bridge_weight") = 0.3, py::arg("gaussian_weight") = 0.2,
             py::arg("obstacle_weight") = 0.0, py::arg("sampler_stddev") = 0.0, py::arg("sampler_attempts") = 20,
             py::arg("expansion_milestones") = 2000, py::arg("expansion_step") = 100, py::arg("bridge_attempts") = 30,
             py::arg("seed") = 1)
        .def_readwrite("milestones", &RoadmapParams::milestones)
        .def_readwrite("k_neighbors", &RoadmapParams::kNeighbors)
        .def_readwrite("star", &RoadmapParams::star)
        .def_readwrite("uniform_weight", &RoadmapParams::uniformWeight)
        .def_readwrite("bridge_weight", &RoadmapParams::bridgeWeight)
        .def_readwrite("gaussian_weight", &RoadmapParams::gaussianWeight)
        .def_readwrite("obstacle_weight", &RoadmapParams::obstacleWeight)
        .def_readwrite("sampler_stddev", &RoadmapParams::samplerStdDev)
        .def_readwrite("sampler_attempts", &RoadmapParams::samplerAttempts)
        .def_readwrite("expansion_milestones", &RoadmapParams::expansionMilestones)
        .def_readwrite("expansion_step", &RoadmapParams::expansionStep)
        .def_readwrite("bridge_attempts", &RoadmapParams::bridgeAttempts)
        .def_readwrite("seed", &RoadmapParams::seed)
        .def("validate", &RoadmapParams::validate)
        .def("__repr__", [](const RoadmapParams& p) {
            char buf[512];
            std::snprintf(buf, sizeof buf,
                          "RoadmapParams(milestones=%d, k_neighbors=%d, star=%s, uniform_weight=%g, "
                          "bridge_weight=%g, gaussian_weight=%g, obstacle_weight=%g, sampler_stddev=%g, "
                          "sampler_attempts=%d, expansion_milestones=%d, expansion_step=%d, bridge_attempts=%d, "
                          "seed=%u)",
                          p.milestones, p.kNeighbors, p.star ? "True" : "False", p.uniformWeight, p.bridgeWeight,
                          p.gaussianWeight, p.obstacleWeight, p.samplerStdDev, p.samplerAttempts, p.expansionMilestones,
                          p.expansionStep, p.bridgeAttempts, p.seed);
            return std::string(buf);
        });
}

// The Roadmap class and what builds, connects and checks one.
void bindRoadmap(py::module_& m) {
    py::class_<Roadmap>(m, "Roadmap", "A roadmap as plain data: vertices (N, 2), edges (M, 2) and their lengths.")
        .def(py::init([](const py::handle& vertices,
                         const py::array_t<long long, py::array::c_style | py::array::forcecast>& edges,
                         const py::handle& lengths) {
                 std::vector<Point2> v = toPoints(vertices, "vertices");
                 if (edges.size() > 0 && (edges.ndim() != 2 || edges.shape(1) != 2))
                     throw InputError("edges", "expected an (M, 2) array");
                 const std::size_t m = edges.size() / 2;
                 std::vector<double> len;
                 if (!lengths.is_none()) len = lengths.cast<std::vector<double>>();
                 if (!lengths.is_none() && len.size() != m) throw InputError("lengths", "expected one per edge");
                 std::vector<RoadmapEdge> e(m);
                 for (std::size_t i = 0; i < m; ++i) {
                     e[i].a = static_cast<int>(edges.data()[2 * i]);
                     e[i].b = static_cast<int>(edges.data()[2 * i + 1]);
                     const bool ok = e[i].a >= 0 && e[i].b >= 0 && static_cast<std::size_t>(e[i].a) < v.size() &&
                                     static_cast<std::size_t>(e[i].b) < v.size();
                     if (!ok)
                         throw InputError("edges[" + std::to_string(i) + "]", "names a vertex that does not exist");
                     e[i].length = len.empty() ? distance(v[static_cast<std::size_t>(e[i].a)],
                                                          v[static_cast<std::size_t>(e[i].b)])
                                               : len[i];
                 }
                 return Roadmap(std::move(v), std::move(e));
             }),
             py::arg("vertices"), py::arg("edges"), py::arg("lengths") = py::none(),
             "Lengths default to the Euclidean ones.")
        .def_property_readonly("vertices", [](const Roadmap& r) { return pointsArray(r.vertices()); })
        .def_property_readonly(
            "edges",
            [](const Roadmap& r) {
                py::array_t<std::int64_t> a({static_cast<py::ssize_t>(r.numEdges()), static_cast<py::ssize_t>(2)});
                std::int64_t* p = a.mutable_data();
                for (const RoadmapEdge& e : r.edges()) {
                    *p++ = e.a;
                    *p++ = e.b;
                }
                return a;
            })
        .def_property_readonly("edge_lengths",
                               [](const Roadmap& r) {
                                   std::vector<double> len;
                                   for (const RoadmapEdge& e : r.edges()) len.push_back(e.length);
                                   return vectorArray(len);
                               })
        .def_property_readonly("num_vertices", &Roadmap::numVertices)
        .def_property_readonly("num_edges", &Roadmap::numEdges)
        .def_property_readonly(
            "stats", [](const Roadmap& r) { return statsDict(r.stats()); },
            "sampled_milestones, expansion_milestones, bridge_edges, expansion_rounds, "
            "build_seconds, unconnected (names of required points not joined to the start)")
        .def("component_labels",
             [](const Roadmap& r) {
                 const std::vector<int> l = r.componentLabels();
                 return py::array_t<int>(static_cast<py::ssize_t>(l.size()), l.data());
             })
        .def("save", &Roadmap::save, py::arg("path"), "Writes the text format missionplan.roadmap/1 (exact).")
        .def_static("load", &Roadmap::load, py::arg("path"))
        .def("to_bytes", [](const Roadmap& r) { return py::bytes(r.serialize()); })
        .def_static(
            "from_bytes", [](const py::bytes& b) { return Roadmap::deserialize(std::string(b)); }, py::arg("data"))
        .def(py::pickle([](const Roadmap& r) { return py::bytes(r.serialize()); },
                        [](const py::bytes& b) { return Roadmap::deserialize(std::string(b)); }))
        .def("__repr__", [](const Roadmap& r) {
            return "Roadmap(" + std::to_string(r.numVertices()) + " vertices, " + std::to_string(r.numEdges()) +
                   " edges)";
        });

    m.def(
        "build_roadmap",
        [](const Workspace& ws, const RoadmapParams& params, const py::handle& requiredPoints,
           const py::handle& names) {
            const std::vector<Point2> pts = toPoints(requiredPoints, "required_points");
            std::vector<std::string> n;
            if (!names.is_none()) n = names.cast<std::vector<std::string>>();
            if (!names.is_none() && n.size() != pts.size())
                throw InputError("names", "expected one name per required point");
            std::vector<NamedPoint> req;
            for (std::size_t i = 0; i < pts.size(); ++i)
                req.push_back({n.empty() ? (i == 0 ? "start" : "point " + std::to_string(i)) : n[i], pts[i]});
            RoadmapBuilder builder(ws, params);
            py::gil_scoped_release release;
            return builder.build(req);
        },
        py::arg("workspace"), py::arg("params"), py::arg("required_points"), py::arg("names") = py::none(),
        "The PRM roadmap; required_points[0] is the start, the rest the sites (names for error messages). "
        "Same seed, same roadmap. Raises InputError for a point off the map or in an obstacle; required "
        "points left unconnected are listed in roadmap.stats['unconnected'].");

    m.def(
        "connect_by_grid",
        [](const Roadmap& roadmap, const Workspace& ws, const py::handle& requiredPoints, const py::handle& names,
           double cell, std::size_t maxNodes) {
            const std::vector<Point2> pts = toPoints(requiredPoints, "required_points");
            const auto n = names.cast<std::vector<std::string>>();
            if (n.size() != pts.size()) throw InputError("names", "expected one name per required point");
            std::vector<NamedPoint> req;
            for (std::size_t i = 0; i < pts.size(); ++i) req.push_back({n[i], pts[i]});
            std::vector<std::string> reasons;
            Roadmap out;
            {
                py::gil_scoped_release release;
                out = connectByGrid(roadmap, ws, req, cell, maxNodes, reasons);
            }
            return py::make_tuple(std::move(out), reasons);
        },
        py::arg("roadmap"), py::arg("workspace"), py::arg("required_points"), py::arg("names"), py::arg("cell"),
        py::arg("max_nodes") = 4000000,
        "(roadmap, reasons): each required point (after the start) left unconnected is searched for on a grid "
        "of `cell` metres (A*, the robot's disc); where a way exists the roadmap is connected along it, else "
        "reasons (one per name still in stats['unconnected']) says the whole free space was searched ('' when "
        "the search gave up at max_nodes).");

    m.def(
        "check_roadmap",
        [](const Roadmap& roadmap, const Workspace& ws, std::size_t edgeSamples, const py::handle& requiredPoints,
           const py::handle& names) {
            std::vector<NamedPoint> req;
            if (!requiredPoints.is_none()) {
                const std::vector<Point2> pts = toPoints(requiredPoints, "required_points");
                std::vector<std::string> n;
                if (!names.is_none()) n = names.cast<std::vector<std::string>>();
                if (!n.empty() && n.size() != pts.size())
                    throw InputError("names", "expected one name per required point");
                for (std::size_t i = 0; i < pts.size(); ++i)
                    req.push_back({n.empty() ? "point " + std::to_string(i) : n[i], pts[i]});
            }
            py::gil_scoped_release release;
            return checkRoadmap(roadmap, ws, edgeSamples, req);
        },
        py::arg("roadmap"), py::arg("workspace"), py::arg("edge_samples") = 0, py::arg("required_points") = py::none(),
        py::arg("names") = py::none(),
        "'' when every vertex is valid in the workspace, every edge length is the distance between its ends "
        "and the sampled edges (edge_samples of them spread over the list; 0 = all) are collision-free, "
        "and each required point is a vertex; else the first reason the roadmap does not fit.");
}

// compute_costs and its result.
void bindCosts(py::module_& m) {
    py::class_<CostMatrixResult>(m, "CostMatrixResult",
                                 "Travel costs and leg paths: start_costs (n), costs (n, n), start_paths[i] (S -> i) "
                                 "and paths[i][j] (i -> j) as (P, 2) arrays.")
        .def_readonly("names", &CostMatrixResult::names)
        .def_property_readonly("start_costs", [](const CostMatrixResult& r) { return vectorArray(r.startCosts); })
        .def_property_readonly("costs",
                               [](const CostMatrixResult& r) {
                                   const auto n = static_cast<py::ssize_t>(r.numSites());
                                   return py::array_t<double>({n, n}, r.costs.data());
                               })
        .def_property_readonly("start_paths",
                               [](const CostMatrixResult& r) {
                                   py::list l;
                                   for (const Path& p : r.startPaths) l.append(pointsArray(p.points()));
                                   return l;
                               })
        .def_property_readonly("paths",
                               [](const CostMatrixResult& r) {
                                   const auto n = static_cast<std::size_t>(r.numSites());
                                   py::list rows;
                                   for (std::size_t i = 0; i < n; ++i) {
                                       py::list row;
                                       for (std::size_t j = 0; j < n; ++j)
                                           row.append(pointsArray(r.paths[i * n + j].points()));
                                       rows.append(row);
                                   }
                                   return rows;
                               })
        .def_property_readonly("avoided",
                               [](const CostMatrixResult& r) { return boolArray(r.avoided, r.numSites(), 0); })
        .def_property_readonly("start_reachable",
                               [](const CostMatrixResult& r) { return boolArray(r.startReachable, r.numSites(), 0); })
        .def_property_readonly(
            "reachable", [](const CostMatrixResult& r) { return boolArray(r.reachable, r.numSites(), r.numSites()); })
        .def_readonly("seconds", &CostMatrixResult::seconds)
        .def_property_readonly("num_sites", &CostMatrixResult::numSites);

    m.def(
        "compute_costs",
        [](const Workspace& ws, const Roadmap& roadmap, const py::handle& start, const py::handle& sites, int kAttach,
           bool shortcut, bool tighten, const std::vector<std::string>& avoid, double avoidRadius,
           const py::handle& keepoutDiscs, int threads) {
            const Point2 s = toPoint(start, "start");
            const std::vector<NamedPoint> named = toSites(sites);
            CostOptions options;
            options.kAttach = kAttach;
            options.shortcut = shortcut;
            options.tighten = tighten;
            options.avoid = avoid;
            options.avoidRadius = avoidRadius;
            for (const py::handle& d : keepoutDiscs) {
                std::vector<double> v;
                try {
                    v = d.cast<std::vector<double>>();
                } catch (const py::cast_error&) {}
                if (v.size() != 3) throw InputError("keepout_discs", "expected (x, y, radius) triples");
                options.keepoutDiscs.push_back({{v[0], v[1]}, v[2]});
            }
            options.threads = threads;
            CostMatrixBuilder builder(ws, roadmap, options);
            py::gil_scoped_release release;
            return builder.compute(s, named);
        },
        py::arg("workspace"), py::arg("roadmap"), py::arg("start"), py::arg("sites"), py::kw_only(),
        py::arg("k_attach") = 10, py::arg("shortcut") = true, py::arg("tighten") = true,
        py::arg("avoid") = std::vector<std::string>{}, py::arg("avoid_radius") = 0.0,
        py::arg("keepout_discs") = py::list(), py::arg("threads") = 0,
        "Costs over the roadmap: sites as {name: (x, y)} or [(name, (x, y)), ...]. One Dijkstra per source; "
        "each leg's path shortened against the collision checker, its length the cost. Avoided sites get a "
        "keep-out disc of avoid_radius that other legs' paths stay out of; their own entries are computed "
        "with their disc lifted and are inf where still unreachable (see reachable). keepout_discs: further "
        "(x, y, radius) discs every path stays out of (never lifted). Raises InputError naming "
        "the site: off the map, in an obstacle or keep-out region, or 'R2 is unreachable from the start'. "
        "threads=0 uses one per hardware thread (at most 8); the result does not depend on it.");
}

}  // namespace

void bindGeometry(py::module_& m) {
    bindWorkspace(m);
    bindRoadmapParams(m);
    bindRoadmap(m);
    bindCosts(m);
}

}  // namespace missionplan::bindings
