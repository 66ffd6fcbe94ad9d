//! Mass properties of the ground-truth meshes against `tests/data/index.json`.

mod common;

use graspd::geometry::MassProperties;

#[test]
fn true_meshes_have_the_ground_truth_volume_and_centre_of_mass() {
    for object in common::objects() {
        let id = object["id"].as_str().unwrap();
        let mesh = common::true_mesh(id);
        assert!(
            mesh.topology().is_closed_manifold(),
            "{id}: {:?}",
            mesh.topology()
        );
        let mass = MassProperties::of(&mesh).unwrap_or_else(|| panic!("{id}: no volume"));
        let volume = object["volume"].as_f64().unwrap();
        assert!(
            (mass.volume / volume - 1.0).abs() < 1e-6,
            "{id}: volume {} vs {volume}",
            mass.volume
        );
        let com = common::point(&object["center_of_mass"]);
        let diagonal = object["bounding_box"]["diagonal"].as_f64().unwrap();
        assert!(
            (mass.center_of_mass - com).norm() < 1e-6 * diagonal,
            "{id}: centre of mass"
        );
        let area = object["surface_area"].as_f64().unwrap();
        assert!(
            (mesh.surface_area() / area - 1.0).abs() < 1e-6,
            "{id}: area"
        );
        let moments = common::numbers(&object["inertia"]["principal_moments"]);
        for (got, want) in mass.principal_moments.iter().zip(&moments) {
            assert!(
                (got / want - 1.0).abs() < 1e-5,
                "{id}: moments {:?} vs {moments:?}",
                mass.principal_moments
            );
        }
    }
}
