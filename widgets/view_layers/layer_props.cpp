#include "widgets/view_layers/layer_props.h"

#include "widgets/units.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>

namespace spine::widgets {

vtkSmartPointer<vtkPolyData> toPolyData(const engine::TriMesh& mesh) {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertices.size()));
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Eigen::Vector3d p = mesh.vertices[i] * kMmPerM;
        points->SetPoint(static_cast<vtkIdType>(i), p.x(), p.y(), p.z());
    }
    vtkNew<vtkCellArray> polys;
    polys->AllocateExact(static_cast<vtkIdType>(mesh.triangles.size()),
                         static_cast<vtkIdType>(3 * mesh.triangles.size()));
    for (const auto& t : mesh.triangles) {
        const vtkIdType ids[3] = {t[0], t[1], t[2]};
        polys->InsertNextCell(3, ids);
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(polys);
    if (mesh.normals.size() == mesh.vertices.size() && !mesh.normals.empty()) {
        vtkNew<vtkDoubleArray> normals;
        normals->SetNumberOfComponents(3);
        normals->SetName("Normals");
        normals->SetNumberOfTuples(static_cast<vtkIdType>(mesh.normals.size()));
        for (std::size_t i = 0; i < mesh.normals.size(); ++i)
            normals->SetTuple3(static_cast<vtkIdType>(i), mesh.normals[i].x(), mesh.normals[i].y(),
                               mesh.normals[i].z());
        poly->GetPointData()->SetNormals(normals);
        return poly;
    }
    vtkNew<vtkPolyDataNormals> normalsFilter;
    normalsFilter->SetInputData(poly);
    normalsFilter->SetFeatureAngle(60.0);
    normalsFilter->SplittingOn();
    normalsFilter->ConsistencyOff();
    normalsFilter->AutoOrientNormalsOff();
    normalsFilter->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(normalsFilter->GetOutput());
    return out;
}

vtkSmartPointer<vtkMatrix4x4> toVtkMatrix(const Eigen::Isometry3d& X) {
    auto m = vtkSmartPointer<vtkMatrix4x4>::New();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            m->SetElement(r, c, X.linear()(r, c));
        m->SetElement(r, 3, X.translation()(r) * kMmPerM);
    }
    return m;
}

vtkSmartPointer<vtkMatrix4x4> translationMatrix(const Eigen::Vector3d& d_mm) {
    auto m = vtkSmartPointer<vtkMatrix4x4>::New();
    for (int r = 0; r < 3; ++r)
        m->SetElement(r, 3, d_mm(r));
    return m;
}

vtkSmartPointer<vtkActor> makeSurfaceActor(vtkPolyData* poly) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    vtkProperty* prop = actor->GetProperty();
    prop->SetInterpolationToPhong();
    prop->SetAmbient(0.12);
    prop->SetDiffuse(0.85);
    prop->SetSpecular(0.18);
    prop->SetSpecularPower(18.0);
    return actor;
}

void setActorColor(vtkActor* actor, const QColor& c) {
    actor->GetProperty()->SetColor(c.redF(), c.greenF(), c.blueF());
}

QColor actorColorOf(vtkActor* actor) {
    if (actor == nullptr)
        return {};
    double c[3];
    actor->GetProperty()->GetColor(c);
    return QColor::fromRgbF(static_cast<float>(c[0]), static_cast<float>(c[1]),
                            static_cast<float>(c[2]));
}

} // namespace spine::widgets
