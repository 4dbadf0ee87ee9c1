#pragma once
// VTU snapshots of a ParticleStore: a VTK XML UnstructuredGrid with one VTK_VERTEX cell per
// local particle (the halo is not written). Every field of the store becomes a PointData
// array under its label, except `position`, which becomes the Points. Points and vector fields
// always have 3 components (z = 0 in 2D, for ParaView only). The simulated time is a FieldData
// array TIME (ascii, shortest round-trip decimal), so a snapshot is self-describing.
//
// Layout, all binary data in one appended raw block (fast and compact):
//   <VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">
//     <UnstructuredGrid><FieldData> TIME </FieldData>
//       <Piece NumberOfPoints="N" NumberOfCells="N">
//         <PointData> one DataArray per field, format="appended" offset="..." </PointData>
//         <Points> position </Points>
//         <Cells> connectivity (Int32, i), offsets (Int32, i+1), types (UInt8, 1) </Cells>
//     </Piece></UnstructuredGrid>
//     <AppendedData encoding="raw">_ [UInt64 byte count][bytes] ... </AppendedData>
//   </VTKFile>
// An array's offset counts bytes from just after the '_' to its byte-count header.
// Element types: float64 -> Float64, int64 -> Int64, int32 -> Int32, uint8 -> UInt8 (kind).
#include <filesystem>
#include <span>
#include <string>

#include "ryushi/core/particle_store.hpp"

namespace ryushi::io {

/// Write the local particles of `store` to `path` (atomically: see atomic_file.hpp).
/// `fields` lists the labels to write (empty = every field; the points are always written);
/// a label the store does not have is an Error naming it and the labels it has.
template <int dim>
void write_vtu(const std::filesystem::path& path, const ParticleStore<dim>& store, double time,
               std::span<const std::string> fields = {});

extern template void write_vtu<2>(const std::filesystem::path&, const ParticleStore<2>&, double,
                                  std::span<const std::string>);
extern template void write_vtu<3>(const std::filesystem::path&, const ParticleStore<3>&, double,
                                  std::span<const std::string>);

/// VTK XML name of an element type ("Float64", "Int64", "Int32", "UInt8").
std::string_view vtk_type_name(ScalarType type);

}  // namespace ryushi::io
