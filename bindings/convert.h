#pragma once
// The one conversion layer between numpy and the library's types, included first by every
// bind_<module>.cpp:
//   Pose (4, 4), Eigen::Matrix3d (3, 3), Eigen::Vector3d (3,), robot::Joints (6,), PointMatrix (N, 3)
//   (a single (3,) point is one row) and MeshFaces (F, 3): float64 (int32 for faces) arrays, any
//   array-like input (lists too) converted once; outputs are new numpy arrays.
//   std::vector of Pose / Matrix3d / Vector3d / Joints: stacks (n, 4, 4), (n, 3, 3), (n, 3), (n, 6);
//   std::vector<double>: (n,).
// A wrong shape is a ValueError that says what was expected and what came (pybind11 gives a
// caster no argument name; the shapes are those of the documented signature). Other Eigen types
// (VectorXd, MatrixXd, Ref) use pybind11's Eigen casters. Results are py::class_ with read-only
// attributes and to_dict(), which is the result's one to_json from lib (the CLI's JSON) as Python.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/describe.h"
#include "core/option_table.h"
#include "core/point_matrix.h"
#include "core/rigid_transform.h"
#include "core/triangle_mesh.h"
#include "robot/robot_model.h"

namespace cm::mapping {
struct StimulationRecords;
}

namespace cm::py_bindings {
namespace py = pybind11;

// "(4, 4)", "(N, 3)", "(6,)" for a matrix type; with a leading "n, " for stacks.
template <class T>
std::string shape_text(bool stack = false) {
  auto dim = [](int d, const char* any) { return d < 0 ? std::string(any) : std::to_string(d); };
  std::string s = stack ? "(n, " : "(";
  if (T::ColsAtCompileTime == 1) return s + dim(T::RowsAtCompileTime, "N") + (stack ? ")" : ",)");
  return s + dim(T::RowsAtCompileTime, "N") + ", " + dim(T::ColsAtCompileTime, "3") + ")";
}

// numpy's shape tuple as text: "(2, 3)", "(5,)".
inline std::string shape_of(const py::array& a) { return py::str(a.attr("shape")); }

// Row-major storage of one T (column vectors stay column-major, Eigen's rule).
template <class T>
using RowMajorOf = Eigen::Matrix<typename T::Scalar, T::RowsAtCompileTime, T::ColsAtCompileTime,
                                 T::ColsAtCompileTime == 1 ? Eigen::ColMajor : Eigen::RowMajor>;

// Input arrays as C-contiguous T::Scalar; null when the object is not array-like (a TypeError
// follows from pybind11), a ValueError when its shape is not `ndim` dims ending in `tail`.
template <class T>
py::array_t<typename T::Scalar, py::array::c_style | py::array::forcecast> load_array(py::handle src, bool convert,
                                                                                      bool stack) {
  using A = py::array_t<typename T::Scalar, py::array::c_style | py::array::forcecast>;
  if (!convert && !A::check_(src)) return A();
  A a = A::ensure(src);
  if (!a) return a;
  constexpr int R = T::RowsAtCompileTime, C = T::ColsAtCompileTime;
  const int lead = stack ? 1 : 0;
  bool ok;
  if (C == 1)
    ok = a.ndim() == 1 + lead && (R < 0 || a.shape(lead) == R);
  else if (!stack && R < 0 && a.ndim() == 1)
    ok = a.shape(0) == C;  // one point
  else
    ok = a.ndim() == 2 + lead && (R < 0 || a.shape(lead) == R) && a.shape(lead + 1) == C;
  if (!ok) {
    if (!convert) return A();
    throw py::value_error("expected an array of shape " + shape_text<T>(stack) + ", got shape " + shape_of(a));
  }
  return a;
}

py::object json_to_python(const nlohmann::json& j);
using namespace pybind11::literals;  // "name"_a for py::arg("name")

// The class name of a C++ one: without its namespace.
inline const char* python_name(const char* cpp) {
  const char* colon = std::strrchr(cpp, ':');
  return colon ? colon + 1 : cpp;
}

// A lib struct described by CM_DESCRIBE (core/describe.h) as a Python class: its fields as
// read-only attributes, the class docstring listing them with their docs, and, where lib has its
// to_json (`void to_json(json&, const T&)` or `json to_json(const T&)`), to_dict(): that JSON as
// Python values, i.e. the CLI's keys and units. bind_results<A, B>(scope) binds several.
template <class T, class = void>
struct returns_json : std::false_type {};
template <class T>
struct returns_json<T, std::void_t<decltype(to_json(std::declval<const T&>()))>> : std::true_type {};

template <class T>
py::class_<T> bind_result(py::handle scope) {
  const auto d = description_of<T>();
  std::string doc = std::string(d.doc) + "\n\nAttributes:";
  for_each_field<T>([&doc](const auto& f) { doc += std::string("\n    ") + f.name + (*f.doc ? ": " : "") + f.doc; });
  py::class_<T> c(scope, python_name(d.name), doc.c_str());
  for_each_field<T>([&c](const auto& f) {
    if constexpr (std::is_member_object_pointer_v<decltype(f.get)>)
      c.def_readonly(f.name, f.get, f.doc);
    else
      c.def_property_readonly(
          f.name, [get = f.get](const T& t) { return std::invoke(get, t); }, f.doc);
  });
  const char* to_dict_doc = "the CLI's JSON (keys, units) as Python";
  if constexpr (returns_json<T>::value)
    c.def(
        "to_dict", [](const T& r) { return nlohmann::json(to_json(r)); }, to_dict_doc);
  else if constexpr (std::is_constructible_v<nlohmann::json, const T&>)  // to_json(json&, const T&)
    c.def(
        "to_dict", [](const T& r) { return nlohmann::json(r); }, to_dict_doc);
  return c;
}
template <class... T>
void bind_results(py::handle scope) {
  (bind_result<T>(scope), ...);
}

// Option structs as keyword arguments, from their lib tables (core/option_table.h). An option
// struct T is bound once as a Python class (bind_options) whose read-write attributes are its
// options, named and documented as the table says (the CLI's names, '-' as '_'); a function takes
// them as **options (def_options) set on T's defaults, nested structs' options included, so every
// default is the struct's own, and its docstring lists them with those defaults.
template <class T>
void bind_options(py::handle scope) {
  if (py::detail::get_type_info(typeid(T))) return;
  std::string doc;
  for_each_entry<T>([&doc](const auto& e) {
    if constexpr (is_nest<std::decay_t<decltype(e)>>::value)
      doc += std::string("the options of ") + option_table_of<std::decay_t<decltype(T{}.*e.member)>>().name + "; ";
    else
      doc += std::string(e.name) + ": " + e.help + "; ";
  });
  py::class_<T> c(scope, option_table_of<T>().name, doc.substr(0, doc.size() - 2).c_str());
  c.def(py::init<>());
  for_each_entry<T>([&](const auto& e) {
    using E = std::decay_t<decltype(e)>;
    if constexpr (is_nest<E>::value) {
      bind_options<std::decay_t<decltype(std::declval<T&>().*e.member)>>(scope);
    } else {
      using V = typename decltype(e.access)::value_type;
      c.def_property(
          e.name, [a = e.access](const T& t) { return a.get(t); }, [a = e.access](T& t, const V& v) { a.set(t, v); },
          e.help);
    }
  });
}
template <class... T>
void bind_option_classes(py::handle scope) {
  (bind_options<T>(scope), ...);
}

// Sets the keyword option `key` on target (or on a nested struct); false when T has no such option.
template <class T>
bool set_option(T& target, const std::string& key, py::handle value) {
  return any_entry<T>([&](const auto& e) {
    if constexpr (is_nest<std::decay_t<decltype(e)>>::value) {
      return set_option(target.*e.member, key, value);
    } else {
      if (key != e.name) return false;
      py::cast(&target, py::return_value_policy::reference).attr(e.name) = value;
      return true;
    }
  });
}

// " a=1, b='x'," for the options of `values`.
template <class T>
std::string option_list(const T& values) {
  std::string s;
  for_each_entry<T>([&](const auto& e) {
    if constexpr (is_nest<std::decay_t<decltype(e)>>::value)
      s += option_list(values.*e.member);
    else
      s += " " + std::string(e.name) + "=" + std::string(py::repr(py::cast(e.access.get(values)))) + ",";
  });
  return s;
}

// Sets the keyword options on every target that has each; an unknown keyword is a TypeError as for
// any Python function.
template <class... T>
void set_options(const py::kwargs& options, T&... targets) {
  for (const auto& [key, value] : options) {
    const std::string k = py::str(key);
    if (!(set_option(targets, k, value) | ...)) throw py::type_error("unexpected keyword argument '" + k + "'");
  }
}

// "<doc>\n\nOptions (keyword = default): a=1, b='x', ..." for a function taking **options.
template <class... T>
std::string options_doc(const std::string& doc) {
  std::string s = doc + "\n\nOptions (keyword = default):";
  ((s += option_list(T{})), ...);
  s.back() = '.';
  return s;
}

// def_options<O...>(scope, name, f, doc, "a"_a, ...) binds f(a, ..., const O&...) as
// name(a, ..., **options): the options O... from the keywords, f called without the GIL; the
// classes of O... are bound in scope (bind_options) unless they are already.
template <class... T>
struct types {};
template <class A, size_t... I>
types<std::tuple_element_t<I, A>...> first_types(std::index_sequence<I...>) {
  return {};
}
template <class F>
struct signature;
template <class R, class... A>
struct signature<R(A...)> {  // of pybind11's function_signature_t: a function, pointer or lambda
  using args = std::tuple<A...>;
};

template <class... O, class F, class... L>
auto with_options(F f, types<L...>) {
  return [f](L... lead, const py::kwargs& kw) {
    std::tuple<O...> o;
    std::apply([&kw](O&... x) { set_options(kw, x...); }, o);
    py::gil_scoped_release release;
    return std::apply([&](const O&... x) { return f(std::forward<L>(lead)..., x...); }, o);
  };
}
template <class... O, class S, class F, class... Args>
void def_options(S& scope, const char* name, F f, const std::string& doc, const Args&... args) {
  using A = typename signature<py::detail::function_signature_t<std::decay_t<F>>>::args;
  const auto lead = first_types<A>(std::make_index_sequence<std::tuple_size_v<A> - sizeof...(O)>{});
  (bind_options<O>(scope), ...);
  scope.def(name, with_options<O...>(f, lead), args..., options_doc<O...>(doc).c_str());
}

// A row-major matrix: a field matrix X (n_vertices, n_pulses), a table of rows.
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// A rigid transform T with target ~ T source (Horn), from (N, 3) point arrays.
Pose horn_points(const PointMatrix& source, const PointMatrix& target);

// A mesh from numpy vertices (N, 3) mm and faces (F, 3), validated (cm::InputError naming `what`),
// with the given normals (N, 3) or else area-weighted vertex normals.
TriangleMesh mesh_from_numpy(const PointMatrix& vertices, const MeshFaces& faces, const char* what = "surface",
                             const std::optional<PointMatrix>& normals = std::nullopt);
// Optional per-pulse numbers (None: the library's default).
using Floats = std::optional<std::vector<double>>;
// Stimulation records from arrays (bind_mapping.cpp): poses (n, 4, 4), responses (n,) or (n, m);
// None muscles or didt: make_stimulation_records' defaults.
mapping::StimulationRecords stimulation_records(const std::vector<Pose>& poses, const Eigen::MatrixXd& responses,
                                                const std::optional<std::vector<std::string>>& muscles,
                                                const Floats& didt);

void bind_core(py::module_& m);
void bind_io(py::module_& m);
void bind_coil(py::module_& m);
void bind_field(py::module_& m);
void bind_calibration(py::module_& m);
void bind_robot(py::module_& m);
void bind_planning(py::module_& m);
void bind_planning_head(py::module_& m);
void bind_planning_safety(py::module_& m);
void bind_stats(py::module_& m);
void bind_mapping(py::module_& m);
void bind_map_uncertainty(py::module_& m);  // after bind_mapping: adds to corticomap.mapping
void bind_next_site(py::module_& m);        // after bind_mapping: adds to corticomap.mapping
void bind_registration(py::module_& m);
void bind_headmodel(py::module_& m);
void bind_navigator(py::module_& m);

}  // namespace cm::py_bindings

namespace pybind11::detail {

// JSON out (the results' to_json) as plain Python values.
template <>
struct type_caster<nlohmann::json> {
  PYBIND11_TYPE_CASTER(nlohmann::json, const_name("object"));
  bool load(handle, bool) { return false; }
  static handle cast(const nlohmann::json& j, return_value_policy, handle) {
    return cm::py_bindings::json_to_python(j).release();
  }
};

// Arrays returned for attributes (policy reference_internal: def_readonly, def_property_readonly)
// are read-only copies; function results are plain writeable arrays.
inline handle finish_array(array a, return_value_policy policy) {
  if (policy == return_value_policy::reference_internal || policy == return_value_policy::reference)
    array_proxy(a.ptr())->flags &= ~npy_api::NPY_ARRAY_WRITEABLE_;
  return a.release();
}

// One fixed-shape Eigen matrix (rows may be dynamic).
template <class T>
struct cm_matrix_caster {
  bool load(handle src, bool convert) {
    auto a = cm::py_bindings::load_array<T>(src, convert, false);
    if (!a) return false;
    const Eigen::Index rows = T::ColsAtCompileTime == 1 ? a.shape(0) : (a.ndim() == 1 ? 1 : a.shape(0));
    value = Eigen::Map<const cm::py_bindings::RowMajorOf<T>>(a.data(), rows, T::ColsAtCompileTime);
    return true;
  }
  static handle cast(const T& v, return_value_policy policy, handle) {
    using S = typename T::Scalar;
    array_t<S> a = T::ColsAtCompileTime == 1 ? array_t<S>({ssize_t(v.rows())})
                                             : array_t<S>({ssize_t(v.rows()), ssize_t(v.cols())});
    Eigen::Map<cm::py_bindings::RowMajorOf<T>>(a.mutable_data(), v.rows(), v.cols()) = v;
    return finish_array(a, policy);
  }
  PYBIND11_TYPE_CASTER(T, const_name("numpy.ndarray"));
};

// A stack of fixed-size Eigen matrices: leading axis n.
template <class T>
struct cm_stack_caster {
  using V = std::vector<T>;
  bool load(handle src, bool convert) {
    auto a = cm::py_bindings::load_array<T>(src, convert, true);
    if (!a) return false;
    value.resize(size_t(a.shape(0)));
    for (size_t i = 0; i < value.size(); ++i)
      value[i] = Eigen::Map<const cm::py_bindings::RowMajorOf<T>>(a.data() + i * T::SizeAtCompileTime);
    return true;
  }
  static handle cast(const V& v, return_value_policy policy, handle) {
    using S = typename T::Scalar;
    std::vector<ssize_t> shape{ssize_t(v.size()), T::RowsAtCompileTime};
    if (T::ColsAtCompileTime != 1) shape.push_back(T::ColsAtCompileTime);
    array_t<S> a(shape);
    for (size_t i = 0; i < v.size(); ++i)
      Eigen::Map<cm::py_bindings::RowMajorOf<T>>(a.mutable_data() + i * T::SizeAtCompileTime) = v[i];
    return finish_array(a, policy);
  }
  PYBIND11_TYPE_CASTER(V, const_name("numpy.ndarray"));
};

// std::vector<double>: a float64 array (n,) both ways (lists and tuples are accepted).
template <>
struct type_caster<std::vector<double>> {
  bool load(handle src, bool convert) {
    const auto a = cm::py_bindings::load_array<Eigen::VectorXd>(src, convert, false);
    if (a) value.assign(a.data(), a.data() + a.size());
    return bool(a);
  }
  static handle cast(const std::vector<double>& v, return_value_policy policy, handle parent) {
    const Eigen::Map<const Eigen::VectorXd> column(v.data(), Eigen::Index(v.size()));
    return cm_matrix_caster<Eigen::VectorXd>::cast(column, policy, parent);
  }
  PYBIND11_TYPE_CASTER(std::vector<double>, const_name("numpy.ndarray"));
};

// MeshFaces (F, 3): any integer dtype, or floats holding whole numbers, checked before narrowing to
// int (an int64 index 2^32 + 1 must not wrap to 1); the range [0, n_vertices) is validate_mesh's.
// Out as any matrix: an int32 array (F, 3).
template <>
struct type_caster<cm::MeshFaces> : cm_matrix_caster<cm::MeshFaces> {
  bool load(handle src, bool convert) {
    if (!convert && !isinstance<array>(src)) return false;
    const array a = module_::import("numpy").attr("asarray")(src);  // lists of lists too
    if (a.ndim() != 2 || a.shape(1) != 3)
      throw value_error("expected faces of shape (F, 3), got shape " + cm::py_bindings::shape_of(a));
    const char kind = a.dtype().kind();
    if (kind == 'f') {
      const auto d = array_t<double, array::c_style | array::forcecast>::ensure(a);
      for (ssize_t i = 0; i < d.size(); ++i)
        if (!(d.data()[i] == std::floor(d.data()[i])))
          throw value_error("faces: face " + std::to_string(i / 3) + " has the non-integer index " +
                            std::to_string(d.data()[i]) + " (expected integer vertex indices)");
    } else if (kind != 'i' && kind != 'u') {
      throw value_error("faces must hold integer vertex indices (got dtype " + std::string(str(a.dtype())) + ")");
    }
    const auto f = array_t<long long, array::c_style | array::forcecast>::ensure(a);
    value.resize(a.shape(0), 3);
    for (ssize_t i = 0; i < f.size(); ++i) {
      const long long v = f.data()[i];
      if (v < 0 || v > std::numeric_limits<int>::max())
        throw value_error("faces: face " + std::to_string(i / 3) + " refers to vertex " + std::to_string(v) +
                          " (expected a vertex index)");
      value.data()[i] = int(v);
    }
    return true;
  }
};

#define CM_MATRIX_CASTER(T) \
  template <>               \
  struct type_caster<T> : cm_matrix_caster<T> {}
#define CM_STACK_CASTER(T) \
  template <>              \
  struct type_caster<std::vector<T>> : cm_stack_caster<T> {}
CM_MATRIX_CASTER(Eigen::Matrix4d);
CM_MATRIX_CASTER(Eigen::Matrix3d);
CM_MATRIX_CASTER(Eigen::Vector3d);
CM_MATRIX_CASTER(cm::robot::Joints);
CM_MATRIX_CASTER(cm::PointMatrix);
CM_STACK_CASTER(Eigen::Matrix4d);
CM_STACK_CASTER(Eigen::Matrix3d);
CM_STACK_CASTER(Eigen::Vector3d);
CM_STACK_CASTER(cm::robot::Joints);
#undef CM_MATRIX_CASTER
#undef CM_STACK_CASTER

}  // namespace pybind11::detail
