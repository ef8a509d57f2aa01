//! Spatial (6D) vector algebra in compact form: motions, forces, rigid transforms and
//! inertias, after Featherstone, *Rigid Body Dynamics Algorithms* (2008), ch. 2.
//!
//! Conventions (Featherstone's, angular part first):
//! - a motion vector (spatial velocity or acceleration) is (ω, v): angular velocity and
//!   the linear velocity of the body-fixed point at the frame origin;
//! - a force vector is (n, f): moment about the frame origin and linear force;
//! - a [`Transform`] is the placement of a frame B in a frame A (Pinocchio's `aMb`):
//!   a point maps as x_A = R x_B + p, R the rotation A ← B, p the origin of B in A.
//!
//! Every operation works on the 3-vector pieces (rotation + translation, never a full
//! 6×6 product), which is what keeps the recursive algorithms cheap.

use crate::scalar::Real;
use core::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};
use nalgebra::{Matrix3, Vector3};

/// The skew-symmetric cross-product matrix of a, written a× in these docs as
/// Featherstone does: a× b = a × b.
#[inline(always)]
pub fn skew<T: Real>(a: &Vector3<T>) -> Matrix3<T> {
    let z = T::zero();
    Matrix3::new(z, -a.z, a.y, a.z, z, -a.x, -a.y, a.x, z)
}

/// a×b× + b×a× = a bᵀ + b aᵀ − 2 (a·b) 1 (symmetric).
#[inline(always)]
fn skew_anticommutator<T: Real>(a: &Vector3<T>, b: &Vector3<T>) -> Matrix3<T> {
    let d = a.dot(b);
    let e = |i: usize, j: usize| a[i] * b[j] + b[i] * a[j];
    let (m01, m02, m12) = (e(0, 1), e(0, 2), e(1, 2));
    Matrix3::new(
        e(0, 0) - d - d,
        m01,
        m02,
        m01,
        e(1, 1) - d - d,
        m12,
        m02,
        m12,
        e(2, 2) - d - d,
    )
}

/// R S Rᵀ − (u×p× + p×u×) for a symmetric S and a rotation R, computing the six entries
/// of the symmetric result only, with the decomposition Pinocchio's `Symmetric3::rotate`
/// uses (28 multiplications for R S Rᵀ instead of 45): with S = [[a, b, d], [b, c, e],
/// [d, e, f]],
///
/// S = f 1 + L [e₀ e₁]ᵀ + w×,  L = [[a − f, b], [b, c − f], [2d, 2e]],  w = (−e, d, 0),
///
/// so R S Rᵀ = f 1 + (R L)(R [e₀ e₁])ᵀ + (R w)× (R w× Rᵀ = (R w)× for a rotation). Only
/// rows 1 and 2 of R L are formed; the (0, 0) entry follows from the trace, a + c + f.
/// Then entry (i, j) of the anticommutator is u_i p_j + p_i u_j − 2 δ_ij (u·p).
///
/// Assumption: R orthonormal with det R = +1. The validator admits placement rotations
/// with |RᵀR − 1| ≤ 1e-9; for such an R the result differs from the plain product R S Rᵀ
/// by O(|RᵀR − 1| · |S|) (as Pinocchio's does), and by rounding only for an R orthonormal to
/// machine precision (rotations built from angles, as URDF's rpy and the joint's Rz(q)).
#[inline(always)]
fn congruence_minus_anticommutator<T: Real>(
    r: &Matrix3<T>,
    s: &Matrix3<T>,
    u: &Vector3<T>,
    p: &Vector3<T>,
) -> Matrix3<T> {
    let (a, b, c) = (s[(0, 0)], s[(0, 1)], s[(1, 1)]);
    let (d, e, f) = (s[(0, 2)], s[(1, 2)], s[(2, 2)]);
    let l = [[a - f, b], [b, c - f], [d + d, e + e]];
    // Y = rows 1, 2 of R L.
    let y = |i: usize, k: usize| r[(i, 0)] * l[0][k] + r[(i, 1)] * l[1][k] + r[(i, 2)] * l[2][k];
    let (y10, y11, y20, y21) = (y(1, 0), y(1, 1), y(2, 0), y(2, 1));
    // R w.
    let rw = |i: usize| r[(i, 1)] * d - r[(i, 0)] * e;
    let two_d = u.dot(p) * (T::one() + T::one());
    let ac = |i: usize, j: usize| u[i] * p[j] + p[i] * u[j];
    let s11 = y10 * r[(1, 0)] + y11 * r[(1, 1)] + f;
    let s22 = y20 * r[(2, 0)] + y21 * r[(2, 1)] + f;
    let s00 = a + c + f - s11 - s22;
    let m10 = y10 * r[(0, 0)] + y11 * r[(0, 1)] + rw(2) - ac(1, 0);
    let m20 = y20 * r[(0, 0)] + y21 * r[(0, 1)] - rw(1) - ac(2, 0);
    let m21 = y20 * r[(1, 0)] + y21 * r[(1, 1)] + rw(0) - ac(2, 1);
    Matrix3::new(
        s00 - ac(0, 0) + two_d,
        m10,
        m20,
        m10,
        s11 - ac(1, 1) + two_d,
        m21,
        m20,
        m21,
        s22 - ac(2, 2) + two_d,
    )
}

/// A spatial motion vector (ω, v) — a velocity, an acceleration or a joint axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion<T: Real> {
    /// Angular part ω (rad/s, or rad/s² for an acceleration).
    pub angular: Vector3<T>,
    /// Linear part v of the body-fixed point at the frame origin (m/s or m/s²).
    pub linear: Vector3<T>,
}

/// A spatial force vector (n, f): moment about the frame origin and force.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Force<T: Real> {
    /// Moment n about the frame origin (N·m).
    pub angular: Vector3<T>,
    /// Force f (N).
    pub linear: Vector3<T>,
}

impl<T: Real> Motion<T> {
    /// (ω, v).
    #[inline(always)]
    pub fn new(angular: Vector3<T>, linear: Vector3<T>) -> Self {
        Self { angular, linear }
    }

    /// The zero motion.
    #[inline(always)]
    pub fn zero() -> Self {
        Self::new(Vector3::zeros(), Vector3::zeros())
    }

    /// The motion cross product m₁ × m₂ = (ω₁ × ω₂, ω₁ × v₂ + v₁ × ω₂)
    /// (Featherstone 2008, ch. 2, spatial cross products: crm(m₁) m₂).
    #[inline(always)]
    pub fn cross(&self, m: &Motion<T>) -> Motion<T> {
        Motion {
            angular: self.angular.cross(&m.angular),
            linear: self.angular.cross(&m.linear) + self.linear.cross(&m.angular),
        }
    }

    /// The force cross product m ×* f = (ω × n + v × f, ω × f)
    /// (Featherstone 2008, ch. 2: crf(m) f, with crf(m) = −crm(m)ᵀ).
    #[inline(always)]
    pub fn cross_force(&self, f: &Force<T>) -> Force<T> {
        Force {
            angular: self.angular.cross(&f.angular) + self.linear.cross(&f.linear),
            linear: self.angular.cross(&f.linear),
        }
    }

    /// The scalar product m · f = ω·n + v·f: the power a force delivers on a motion
    /// (Featherstone 2008, ch. 2).
    #[inline(always)]
    pub fn dot(&self, f: &Force<T>) -> T {
        self.angular.dot(&f.angular) + self.linear.dot(&f.linear)
    }
}

impl<T: Real> Force<T> {
    /// (n, f).
    #[inline(always)]
    pub fn new(angular: Vector3<T>, linear: Vector3<T>) -> Self {
        Self { angular, linear }
    }

    /// The zero force.
    #[inline(always)]
    pub fn zero() -> Self {
        Self::new(Vector3::zeros(), Vector3::zeros())
    }
}

macro_rules! spatial_vector_ops {
    ($t:ident) => {
        impl<T: Real> Add for $t<T> {
            type Output = Self;
            #[inline(always)]
            fn add(self, o: Self) -> Self {
                Self {
                    angular: self.angular + o.angular,
                    linear: self.linear + o.linear,
                }
            }
        }
        impl<T: Real> Sub for $t<T> {
            type Output = Self;
            #[inline(always)]
            fn sub(self, o: Self) -> Self {
                Self {
                    angular: self.angular - o.angular,
                    linear: self.linear - o.linear,
                }
            }
        }
        impl<T: Real> AddAssign for $t<T> {
            #[inline(always)]
            fn add_assign(&mut self, o: Self) {
                self.angular += o.angular;
                self.linear += o.linear;
            }
        }
        impl<T: Real> SubAssign for $t<T> {
            #[inline(always)]
            fn sub_assign(&mut self, o: Self) {
                self.angular -= o.angular;
                self.linear -= o.linear;
            }
        }
        impl<T: Real> Neg for $t<T> {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                Self {
                    angular: -self.angular,
                    linear: -self.linear,
                }
            }
        }
        impl<T: Real> Mul<T> for $t<T> {
            type Output = Self;
            #[inline(always)]
            fn mul(self, s: T) -> Self {
                Self {
                    angular: self.angular * s,
                    linear: self.linear * s,
                }
            }
        }
    };
}
spatial_vector_ops!(Motion);
spatial_vector_ops!(Force);

/// The placement of a frame B in a frame A: x_A = R x_B + p (Pinocchio's SE3 `aMb`).
///
/// As a Plücker transform it maps motions and forces from B to A
/// (Featherstone 2008, ch. 2, Plücker transforms in (E, r) form, with E = Rᵀ, r = p).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transform<T: Real> {
    /// Rotation R, A ← B.
    pub rotation: Matrix3<T>,
    /// Origin p of B, in A.
    pub translation: Vector3<T>,
}

impl<T: Real> Transform<T> {
    /// (R, p).
    #[inline(always)]
    pub fn new(rotation: Matrix3<T>, translation: Vector3<T>) -> Self {
        Self {
            rotation,
            translation,
        }
    }

    /// The identity placement.
    #[inline(always)]
    pub fn identity() -> Self {
        Self::new(Matrix3::identity(), Vector3::zeros())
    }

    /// aMc = aMb · bMc: R = R₁ R₂, p = p₁ + R₁ p₂.
    #[inline(always)]
    pub fn compose(&self, b_to_c: &Transform<T>) -> Transform<T> {
        Transform {
            rotation: self.rotation * b_to_c.rotation,
            translation: self.translation + self.rotation * b_to_c.translation,
        }
    }

    /// bMa = aMb⁻¹: (Rᵀ, −Rᵀ p).
    #[inline(always)]
    pub fn inverse(&self) -> Transform<T> {
        Transform {
            rotation: self.rotation.transpose(),
            translation: -self.rotation.tr_mul(&self.translation),
        }
    }

    /// A point of B in A: R x + p.
    #[inline(always)]
    pub fn transform_point(&self, x: &Vector3<T>) -> Vector3<T> {
        self.rotation * x + self.translation
    }

    /// A motion from B to A: ω_A = R ω, v_A = R v + p × ω_A.
    #[inline(always)]
    pub fn act_motion(&self, m: &Motion<T>) -> Motion<T> {
        let w = self.rotation * m.angular;
        Motion {
            angular: w,
            linear: self.rotation * m.linear + self.translation.cross(&w),
        }
    }

    /// A motion from A to B: ω_B = Rᵀ ω, v_B = Rᵀ (v − p × ω).
    #[inline(always)]
    pub fn inv_act_motion(&self, m: &Motion<T>) -> Motion<T> {
        Motion {
            angular: self.rotation.tr_mul(&m.angular),
            linear: self
                .rotation
                .tr_mul(&(m.linear - self.translation.cross(&m.angular))),
        }
    }

    /// A force from B to A: f_A = R f, n_A = R n + p × f_A.
    #[inline(always)]
    pub fn act_force(&self, f: &Force<T>) -> Force<T> {
        let lin = self.rotation * f.linear;
        Force {
            angular: self.rotation * f.angular + self.translation.cross(&lin),
            linear: lin,
        }
    }

    /// A force from A to B: f_B = Rᵀ f, n_B = Rᵀ (n − p × f).
    #[inline(always)]
    pub fn inv_act_force(&self, f: &Force<T>) -> Force<T> {
        Force {
            angular: self
                .rotation
                .tr_mul(&(f.angular - self.translation.cross(&f.linear))),
            linear: self.rotation.tr_mul(&f.linear),
        }
    }
}

/// The spatial inertia of a rigid body (or of a composite of rigid bodies) about the
/// frame origin, in the parameters (m, h, I_O):
///
/// 𝐈 = [[I_O, h×], [−h×, m 1]],  h = m c,  I_O = I_C − m c×²
///
/// (Featherstone 2008, ch. 2, rigid-body spatial inertia), with c the centre of mass and
/// I_C the rotational inertia about it. The form is linear in (m, h, I_O), so composite
/// inertias are sums and a zero mass needs no special case. Assumption: I_O symmetric.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidInertia<T: Real> {
    /// Mass m (kg).
    pub mass: T,
    /// First mass moment h = m c (kg·m).
    pub first_moment: Vector3<T>,
    /// Rotational inertia about the frame origin I_O (kg·m², symmetric).
    pub rotational: Matrix3<T>,
}

impl<T: Real> RigidInertia<T> {
    /// The zero inertia.
    #[inline(always)]
    pub fn zero() -> Self {
        Self {
            mass: T::zero(),
            first_moment: Vector3::zeros(),
            rotational: Matrix3::zeros(),
        }
    }

    /// From mass m, centre of mass c and rotational inertia about the COM I_C:
    /// I_O = I_C + m (|c|² 1 − c cᵀ) (parallel-axis theorem).
    pub fn from_mass_com_inertia(mass: T, com: Vector3<T>, inertia_about_com: Matrix3<T>) -> Self {
        let parallel = Matrix3::identity() * com.norm_squared() - com * com.transpose();
        Self {
            mass,
            first_moment: com * mass,
            rotational: inertia_about_com + parallel * mass,
        }
    }

    /// The momentum 𝐈 m = (I_O ω + h × v, m v − h × ω).
    #[inline(always)]
    pub fn apply(&self, m: &Motion<T>) -> Force<T> {
        Force {
            angular: self.rotational * m.angular + self.first_moment.cross(&m.linear),
            linear: m.linear * self.mass - self.first_moment.cross(&m.angular),
        }
    }

    /// The inertia expressed in frame A, `self` being expressed in B and `x` = aMb:
    /// 𝐈_A = X* 𝐈_B X⁻¹, i.e. h_A = R h + m p and
    /// I_O,A = R I_O Rᵀ − ((R h)×p× + p×(R h)×) − m p×²
    ///       = R I_O Rᵀ − (u×p× + p×u×) with u = R h + (m/2) p.
    #[inline(always)]
    pub fn transformed(&self, x: &Transform<T>) -> RigidInertia<T> {
        let r = &x.rotation;
        let p = &x.translation;
        let hr = r * self.first_moment;
        let u = hr + p * (self.mass / (T::one() + T::one()));
        RigidInertia {
            mass: self.mass,
            first_moment: hr + p * self.mass,
            rotational: congruence_minus_anticommutator(r, &self.rotational, &u, p),
        }
    }

    /// Entry (2, 2) of the rotational inertia of [`transformed`](Self::transformed),
    /// alone: with u = R h + (m/2) p and R₂ the last row of R,
    /// I_O,A(2, 2) = R₂ I_O R₂ᵀ − 2 u_z p_z + 2 (u·p) = R₂ I_O R₂ᵀ + 2 (u_x p_x + u_y p_y).
    #[inline(always)]
    pub(crate) fn transformed_zz(&self, x: &Transform<T>) -> T {
        let r2 = x.rotation.row(2).transpose();
        let p = &x.translation;
        let half_m = self.mass / (T::one() + T::one());
        let ux = x.rotation.row(0).transpose().dot(&self.first_moment) + p.x * half_m;
        let uy = x.rotation.row(1).transpose().dot(&self.first_moment) + p.y * half_m;
        let d = ux * p.x + uy * p.y;
        r2.dot(&(self.rotational * r2)) + d + d
    }

    /// The time derivative of this inertia (expressed in a fixed frame) when the body
    /// moves with spatial velocity `v` = (ω, ν) in that frame:
    /// d𝐈/dt = v ×* 𝐈 − 𝐈 v× (Featherstone 2008, ch. 2; Pinocchio's `Inertia::variation`).
    ///
    /// It is again of the (m, h, I_O) form, with ṁ = 0, ḣ = ω × h + m ν and
    /// İ_O = ω× I_O − I_O ω× − (ν×h× + h×ν×).
    #[inline(always)]
    pub fn rate(&self, v: &Motion<T>) -> RigidInertia<T> {
        let w = skew(&v.angular);
        let io = &self.rotational;
        RigidInertia {
            mass: T::zero(),
            first_moment: v.angular.cross(&self.first_moment) + v.linear * self.mass,
            rotational: w * io - io * w - skew_anticommutator(&v.linear, &self.first_moment),
        }
    }
}

impl<T: Real> Add for RigidInertia<T> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self {
            mass: self.mass + o.mass,
            first_moment: self.first_moment + o.first_moment,
            rotational: self.rotational + o.rotational,
        }
    }
}

impl<T: Real> AddAssign for RigidInertia<T> {
    #[inline(always)]
    fn add_assign(&mut self, o: Self) {
        self.mass += o.mass;
        self.first_moment += o.first_moment;
        self.rotational += o.rotational;
    }
}

/// A general symmetric 6×6 spatial inertia [[A, B], [Bᵀ, D]] (A, D symmetric), as the
/// articulated-body inertia of Featherstone 2008, ch. 7, is; a [`RigidInertia`] is the
/// special case A = I_O, B = h×, D = m 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArticulatedInertia<T: Real> {
    /// Angular–angular block A (symmetric).
    pub aa: Matrix3<T>,
    /// Angular–linear block B (moment from linear motion).
    pub al: Matrix3<T>,
    /// Linear–linear block D (symmetric).
    pub ll: Matrix3<T>,
}

impl<T: Real> ArticulatedInertia<T> {
    /// The zero inertia.
    #[inline(always)]
    pub fn zero() -> Self {
        Self {
            aa: Matrix3::zeros(),
            al: Matrix3::zeros(),
            ll: Matrix3::zeros(),
        }
    }

    /// The 6×6 form of a rigid-body inertia.
    #[inline(always)]
    pub fn from_rigid(i: &RigidInertia<T>) -> Self {
        Self {
            aa: i.rotational,
            al: skew(&i.first_moment),
            ll: Matrix3::identity() * i.mass,
        }
    }

    /// 𝐈 m = (A ω + B v, Bᵀ ω + D v).
    #[inline(always)]
    pub fn apply(&self, m: &Motion<T>) -> Force<T> {
        Force {
            angular: self.aa * m.angular + self.al * m.linear,
            linear: self.al.tr_mul(&m.angular) + self.ll * m.linear,
        }
    }

    /// 𝐈 − u uᵀ / d for a force u, the rank-one update of ABA (Featherstone 2008,
    /// Table 7.1: Iᵃ = I^A − U D⁻¹ Uᵀ). `inv_d` = 1/d.
    #[inline(always)]
    pub fn sub_rank_one(&mut self, u: &Force<T>, inv_d: T) {
        let ua = u.angular * inv_d;
        let ul = u.linear * inv_d;
        self.aa -= ua * u.angular.transpose();
        self.al -= ua * u.linear.transpose();
        self.ll -= ul * u.linear.transpose();
    }

    /// The inertia expressed in frame A, `self` being expressed in B and `x` = aMb:
    /// 𝐈_A = X* 𝐈_B X⁻¹. With the rotated blocks A_r = R A Rᵀ, B_r = R B Rᵀ,
    /// D_r = R D Rᵀ and P = p×:
    /// A' = A_r + P B_rᵀ − B_r P − P D_r P,  B' = B_r + P D_r,  D' = D_r.
    #[inline(always)]
    pub fn transformed(&self, x: &Transform<T>) -> ArticulatedInertia<T> {
        let r = &x.rotation;
        let rt = r.transpose();
        let a = r * self.aa * rt;
        let b = r * self.al * rt;
        let d = r * self.ll * rt;
        let p = skew(&x.translation);
        let pd = p * d;
        let pbt = p * b.transpose();
        ArticulatedInertia {
            aa: a + pbt + pbt.transpose() - pd * p,
            al: b + pd,
            ll: d,
        }
    }
}

impl<T: Real> AddAssign for ArticulatedInertia<T> {
    #[inline(always)]
    fn add_assign(&mut self, o: Self) {
        self.aa += o.aa;
        self.al += o.al;
        self.ll += o.ll;
    }
}
