#pragma once
// The device engine's common pieces (included by device_engine_impl.hpp, once per device system:
// FROUDE_DEVICE_NS names it): device vectors, raw pointers, the reductions' operators and the
// cell corners that positions are stored against.
#include <thrust/binary_search.h>
#include <thrust/copy.h>
#include <thrust/count.h>
#include <thrust/device_vector.h>
#include <thrust/execution_policy.h>
#include <thrust/fill.h>
#include <thrust/for_each.h>
#include <thrust/gather.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/iterator/zip_iterator.h>
#include <thrust/sequence.h>
#include <thrust/sort.h>
#include <thrust/transform.h>
#include <thrust/transform_reduce.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "froude/backends/device/device_engine.hpp"
#include "froude/neighbours/domain.hpp"
#include "froude/sph/fluid_pair.hpp"
#include "froude/sph/kernels.hpp"
#include "froude/sph/integrator_updates.hpp"
#include "froude/sph/particle_guard.hpp"


namespace froude::device::FROUDE_DEVICE_NS {
namespace {

template <class T>
using dvec = thrust::device_vector<T>;
using Index = std::size_t;

template <class T>
T* raw(dvec<T>& v) { return thrust::raw_pointer_cast(v.data()); }
template <class T>
const T* raw(const dvec<T>& v) { return thrust::raw_pointer_cast(v.data()); }

struct MaxOf {
  FROUDE_HD float operator()(float a, float b) const { return a > b ? a : b; }
};
struct SumOf {
  FROUDE_HD std::uint64_t operator()(std::uint64_t a, std::uint64_t b) const { return a + b; }
};

// Positions are stored as float offsets from the corner of the cell the particle was last sorted
// into (`cell`), as DualSPHysics and GPUSPH keep them: a 5 m tank at dp 0.006 keeps 1e-9 m
// resolution in 4 bytes, and a pair's separation is a float difference of numbers of cell size.
// The corner of a cell, in double (y is 0 in 2-D, where every particle has y = 0).
struct Corners {
  CellGrid g;
  FROUDE_HD void of(std::uint32_t c, double o[3]) const {
    const std::uint32_t nx = std::uint32_t(g.n[0]), ny = std::uint32_t(g.n[1]);
    o[0] = g.origin[0] + double(c % nx) * g.cell[0];
    o[1] = g.dim == 3 ? g.origin[1] + double((c / nx) % ny) * g.cell[1] : 0.0;
    o[2] = g.origin[2] + double(c / (nx * ny)) * g.cell[2];
  }
  FROUDE_HD void of_cell(const int ic[3], double o[3]) const {
    o[0] = g.origin[0] + ic[0] * g.cell[0];
    o[1] = g.dim == 3 ? g.origin[1] + ic[1] * g.cell[1] : 0.0;
    o[2] = g.origin[2] + ic[2] * g.cell[2];
  }
};


} // namespace
} // namespace froude::device::FROUDE_DEVICE_NS
