#include "solver/case_io/body_reader.h"

#include "solver/geometry/body_of_revolution.h"

namespace upanel::case_reading {

CaseBody ReadBody(const CaseNode& n) {
  n.RequireMap("a map of body settings");
  n.CheckKeys({"name", "profile", "ellipsoid", "sphere", "position", "axial_panels",
               "circumferential_panels"});
  CaseBody b;
  if (n.Has("name")) b.name = ReadName(n["name"]);
  std::vector<std::string> shapes;
  for (const char* key : {"profile", "ellipsoid", "sphere"}) {
    if (n.Has(key)) shapes.push_back(key);
  }
  if (shapes.empty()) n.Fail("one of profile, ellipsoid or sphere", "none");
  if (shapes.size() > 1) {
    n[shapes[1]].Fail("only one of profile, ellipsoid or sphere",
                      "both " + shapes[0] + " and " + shapes[1]);
  }
  if (shapes[0] == "profile") {
    b.shape = CaseBody::Shape::kProfile;
    const CaseNode p = n["profile"];
    if (!p.IsList() || p.size() < 3) p.Fail("a list of at least 3 points [x, r]");
    for (int i = 0; i < p.size(); ++i) b.profile.push_back(p[i].Vector2("a point [x, r]"));
  } else if (shapes[0] == "ellipsoid") {
    b.shape = CaseBody::Shape::kEllipsoid;
    const CaseNode e = n["ellipsoid"];
    e.RequireMap("a map {a, b}");
    e.CheckKeys({"a", "b"});
    b.semi_axis_x = e["a"].Number(kPositive, Positive);
    b.semi_axis_r = e["b"].Number(kPositive, Positive);
  } else {
    b.shape = CaseBody::Shape::kSphere;
    const CaseNode s = n["sphere"];
    s.RequireMap("a map {radius}");
    s.CheckKeys({"radius"});
    b.radius = s["radius"].Number(kPositive, Positive);
  }
  b.position = n.Vector3Or("position", Vec3::Zero(), kVector3);
  b.axial_panels = n.IntegerOr("axial_panels", 24, "an integer >= 2", [](int v) { return v >= 2; });
  b.circumferential_panels = n.IntegerOr("circumferential_panels", 24, "an integer >= 3",
                                         [](int v) { return v >= 3; });
  return b;
}

Mesh BodyMesh(const CaseBody& b, const CaseNode& at) {
  BodyOfRevolutionOptions o;
  switch (b.shape) {
    case CaseBody::Shape::kProfile:
      o.profile = b.profile;
      o.axial_intervals = b.axial_panels;
      o.circumferential_intervals = b.circumferential_panels;
      break;
    case CaseBody::Shape::kEllipsoid:
      o = BodyOfRevolution::EllipsoidOptions(b.semi_axis_x, b.semi_axis_r, b.axial_panels,
                                             b.circumferential_panels);
      break;
    case CaseBody::Shape::kSphere:
      o = BodyOfRevolution::EllipsoidOptions(b.radius, b.radius, b.axial_panels,
                                             b.circumferential_panels);
      break;
  }
  o.name = b.name;
  o.origin_body = b.position;
  try {
    return BodyOfRevolution(o).Build();
  } catch (const std::exception& e) {
    at.Fail("a body of revolution the builder accepts", e.what());
  }
}

}  // namespace upanel::case_reading
