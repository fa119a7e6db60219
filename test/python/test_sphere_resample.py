"""Maps carried from one cortex onto another through sphere registrations (corticomap.sphere_resample,
group maps across cortices in corticomap.group_map): the ray-cast triangle and barycentric weights
against a brute-force Moller-Trumbore intersection with every triangle (NumPy); exact transfer when the
spheres coincide up to vertex order; a group map over a template subject and a subject on its own cortex
against the resampling by hand; clear errors for what cannot be resampled."""
import os

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from corticomap import group_map, io, sphere_resample, study

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TEMPLATE = os.path.join(ROOT, "meshes", "fsaverage5_pial_lh.vtp")
TEMPLATE_SPHERE = os.path.join(ROOT, "meshes", "fsaverage5_sphere_lh.vtp")


@pytest.fixture(scope="module")
def template():
    v, f, _ = io.read_mesh(TEMPLATE)
    sv, sf, _ = io.read_mesh(TEMPLATE_SPHERE)
    assert len(sv) == len(v) and np.array_equal(sf, f)
    return v, f, sv


def _subject(template, seed, degrees):
    """A 'subject': the template cortex with its vertices in another order, and its registration sphere
    rotated by `degrees` about a random axis (so the subject's anatomy maps onto other template points)."""
    v, f, sv = template
    rng = np.random.default_rng(seed)
    order = rng.permutation(len(v))  # subject vertex i = template vertex order[i]
    inverse = np.argsort(order)
    faces = inverse[f]
    axis = rng.normal(size=3)
    R = Rotation.from_rotvec(np.deg2rad(degrees) * axis / np.linalg.norm(axis)).as_matrix()
    return v[order], faces, sv[order] @ R.T, order


def _brute_force(source_sphere, faces, directions):
    """Moller-Trumbore of the ray 0 + t d (t > 0) with every triangle whose centre lies within 15 degrees of d
    (fsaverage5 triangles span about 4); (face, weights) of the nearest hit."""
    a, b, c = (source_sphere[faces[:, k]] for k in range(3))
    e1, e2 = b - a, c - a
    centres = (a + b + c) / np.linalg.norm(a + b + c, axis=1, keepdims=True)
    out_face, out_w = [], []
    for d in directions:
        near = np.flatnonzero(centres @ d > np.cos(np.deg2rad(15)))  # fsaverage5 triangles span ~4 degrees
        k = _nearest_hit(d, a[near], e1[near], e2[near])
        out_face.append(near[k[0]])
        out_w.append(k[1])
    return np.array(out_face), np.array(out_w)


def _nearest_hit(d, a, e1, e2):
    with np.errstate(divide="ignore", invalid="ignore"):
        p = np.cross(d, e2)
        det = (e1 * p).sum(1)
        s = -a
        u = (s * p).sum(1) / det
        q = np.cross(s, e1)
        w = (q @ d) / det
        t = (e2 * q).sum(1) / det
        ok = (u >= -1e-12) & (w >= -1e-12) & (u + w <= 1 + 1e-12) & (t > 0)
    k = np.flatnonzero(ok)[np.argmin(t[ok])]
    return k, [1 - u[k] - w[k], u[k], w[k]]


def test_ray_cast_weights_equal_brute_force_moller_trumbore(template):
    _, faces, sphere, _ = _subject(template, 1, 4.0)
    target = template[2]
    pick = np.random.default_rng(2).choice(len(target), 150, replace=False)
    face, w = sphere_resample.resample_weights(sphere, faces, target[pick])
    ref_face, ref_w = _brute_force(sphere / np.linalg.norm(sphere, axis=1).mean(), faces,
                                   target[pick] / np.linalg.norm(target[pick], axis=1, keepdims=True))
    # The same triangle (or, for a direction through a shared edge, one with the same interpolant).
    vals = np.random.default_rng(3).normal(size=len(sphere))
    np.testing.assert_allclose((w * vals[faces[face]]).sum(1), (ref_w * vals[faces[ref_face]]).sum(1), atol=1e-9)
    assert np.mean(face == ref_face) > 0.97
    np.testing.assert_allclose(w.sum(1), 1.0, atol=1e-12)


def test_coinciding_spheres_transfer_values_exactly(template):
    _, faces, sphere, order = _subject(template, 4, 0.0)
    values = np.random.default_rng(5).normal(size=len(sphere))  # on the subject's vertices
    out = sphere_resample.resample(values, sphere, faces, template[2])
    expected = np.empty_like(values)
    expected[order] = values  # template vertex order[i] is subject vertex i
    np.testing.assert_allclose(out, expected, atol=1e-9)


def test_a_smooth_map_is_interpolated_to_its_resolution(template):
    v, faces, sphere, _ = _subject(template, 6, 7.0)
    centre = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    gauss = lambda p: np.exp(-np.sum((p / np.linalg.norm(p, axis=1, keepdims=True) - centre) ** 2, 1) / 0.05)  # noqa: E731
    out = sphere_resample.resample(gauss(sphere), sphere, faces, template[2])
    # fsaverage5 spacing is about 4 degrees: the linear interpolation error of this 13-degree Gaussian stays < 2 %.
    assert np.abs(out - gauss(template[2])).max() < 0.02


def test_group_map_resamples_a_subject_on_its_own_cortex(tmp_path, template):
    v, f, sv = template
    sub_v, sub_f, sub_sphere, _ = _subject(template, 7, 5.0)
    cortex2, sphere2 = str(tmp_path / "s2_pial.vtp"), str(tmp_path / "s2_sphere_reg.vtp")
    io.write_vtp(cortex2, sub_v, sub_f)
    io.write_vtp(sphere2, sub_sphere, sub_f)
    rng = np.random.default_rng(8)
    m1, m2 = rng.normal(size=len(v)), rng.normal(size=len(sub_v))
    with study.open_store(str(tmp_path / "g.db"), create=True) as s:
        for subject in ("s1", "s2"):
            s.add_subject(subject)
        s.add_session("s1", "d1", np.eye(4), cortex=TEMPLATE)
        s.add_session("s2", "d1", np.eye(4), cortex=cortex2, sphere_reg=sphere2)
        s.add_map("s1/d1", "APB_kendall", m1, {"cortex_sha256": study.sha256_file(TEMPLATE)})
        s.add_map("s2/d1", "APB_kendall", m2, {"cortex_sha256": study.sha256_file(cortex2)})
        with pytest.raises(ValueError, match="lie on 2 different cortex meshes"):
            group_map.group_map(s, "APB_kendall")
        g = group_map.group_map(s, "APB_kendall", template=TEMPLATE, template_sphere=TEMPLATE_SPHERE)
        assert g["resampled"] == ["s2/d1"] and g["n_subjects"] == 2
        face, w = _brute_force(sub_sphere / 100.0, sub_f, sv / np.linalg.norm(sv, axis=1, keepdims=True))
        by_hand = (w * m2[sub_f[face]]).sum(1)
        np.testing.assert_allclose(g["mean"], (m1 + by_hand) / 2, atol=1e-9)
        assert g["cortex_path"] == os.path.abspath(TEMPLATE)
        # A subject cortex without a sphere registration cannot be resampled.
        s.add_subject("s3")
        cortex3 = str(tmp_path / "s3_pial.vtp")
        io.write_vtp(cortex3, sub_v, sub_f)
        s.add_session("s3", "d1", np.eye(4), cortex=cortex3)
        s.add_map("s3/d1", "APB_kendall", m2, {"cortex_sha256": study.sha256_file(cortex3)})
        with pytest.raises(ValueError, match="'s3/d1' was mapped on its own cortex, which has no sphere registration"):
            group_map.group_map(s, "APB_kendall", template=TEMPLATE, template_sphere=TEMPLATE_SPHERE)
        with pytest.raises(ValueError, match="template and template_sphere go together"):
            group_map.group_map(s, "APB_kendall", template=TEMPLATE)


def test_sphere_registrations_that_do_not_fit_are_refused(tmp_path, template):
    v, f, sv = template
    with study.open_store(str(tmp_path / "e.db"), create=True) as s:
        s.add_subject("s1")
        with pytest.raises(ValueError, match="needs the cortex mesh it registers"):
            s.add_session("s1", "a", np.eye(4), sphere_reg=TEMPLATE_SPHERE)
        small = str(tmp_path / "small.vtp")
        io.write_vtp(small, sv[:3000], f[np.all(f < 3000, axis=1)])
        with pytest.raises(ValueError, match="3000 vertices, but the cortex mesh"):
            s.add_session("s1", "b", np.eye(4), cortex=TEMPLATE, sphere_reg=small)
        with pytest.raises(ValueError, match="not a sphere centred at the origin"):
            s.add_session("s1", "c", np.eye(4), cortex=TEMPLATE, sphere_reg=TEMPLATE)
        assert s.session_keys() == []  # nothing half-written
    with pytest.raises(ValueError, match="values: 5 rows for a source sphere of 10242"):
        sphere_resample.resample(np.zeros(5), sv, f, sv)
