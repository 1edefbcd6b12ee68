//! State-space form of the mechanical model, for python-control, MATLAB and closed-loop studies.
//!
//! - State x = [u_1, u̇_1, u_2, u̇_2, …, u_N, u̇_N]: slosh-mass displacements relative to the tank (m) and their
//!   rates (m/s), in mode order.
//! - Input: the lateral tank acceleration a0 = ẍ0 (m/s²). A displacement input cannot be given a state space: F/x0
//!   grows like s² (an improper transfer function), so feed the acceleration, or put a double differentiator ahead.
//! - Outputs y = [F_x (N), M_0 (N·m)]: force on the tank and moment about the centre of the undisturbed free surface
//!   (memo Eqs., with modal dampers c_n = 2ζ_n m_n ω_n).
//!
//! Per mode: u̇ = u̇, ü = −ω² u − 2ζω u̇ − a0; F = −m_0 a0 + Σ m_n (ω² u + 2ζω u̇);
//! M_0 = −m_0 d_0 a0 + Σ m_n [(d_n ω² + g) u + 2ζω d_n u̇].

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::Serialize;

use super::{ModalDamping, Reaction};
use crate::model::MechanicalModel;

/// A, B, C, D of the model with one input and two outputs; row-major nested vectors for JSON.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StateSpace {
    pub states: Vec<String>,
    pub input: String,
    pub outputs: Vec<String>,
    pub a: Vec<Vec<f64>>,
    pub b: Vec<Vec<f64>>,
    pub c: Vec<Vec<f64>>,
    pub d: Vec<Vec<f64>>,
    pub damping_ratios: Vec<f64>,
}

impl StateSpace {
    pub fn new(model: &MechanicalModel, damping: &ModalDamping) -> Self {
        let n = 2 * model.modes.len();
        let mut a = vec![vec![0.0; n]; n];
        let mut b = vec![vec![0.0]; n];
        let mut c = vec![vec![0.0; n]; 2];
        let mut states = Vec::with_capacity(n);
        let mut zetas = Vec::with_capacity(model.modes.len());
        for (index, mode) in model.modes.iter().enumerate() {
            let (i, j) = (2 * index, 2 * index + 1);
            let omega = mode.omega_rad_s;
            let zeta = damping.zeta(index);
            zetas.push(zeta);
            a[i][j] = 1.0;
            a[j][i] = -omega * omega;
            a[j][j] = -2.0 * zeta * omega;
            b[j][0] = -1.0;
            c[0][i] = mode.mass_kg * omega * omega;
            c[0][j] = mode.mass_kg * 2.0 * zeta * omega;
            c[1][i] =
                mode.mass_kg * (mode.height_from_surface_m * omega * omega + model.accel_m_s2);
            c[1][j] = mode.mass_kg * 2.0 * zeta * omega * mode.height_from_surface_m;
            states.push(format!("u_{}_m", mode.n));
            states.push(format!("u_{}_dot_m_s", mode.n));
        }
        let d = vec![
            vec![-model.fixed_mass_kg],
            vec![-model.fixed_mass_kg * model.fixed_height_memo_from_surface_m],
        ];
        Self {
            states,
            input: "tank_accel_m_s2".into(),
            outputs: vec!["force_n".into(), "moment_n_m".into()],
            a,
            b,
            c,
            d,
            damping_ratios: zetas,
        }
    }

    fn a_matrix(&self) -> DMatrix<f64> {
        let n = self.states.len();
        DMatrix::from_fn(n, n, |i, j| self.a[i][j])
    }

    fn row(reaction: Reaction) -> usize {
        match reaction {
            Reaction::Force => 0,
            Reaction::Moment => 1,
        }
    }

    /// y(s)/a0(s) for one output, by solving (sI − A) X = B: a general evaluation that does not use the model's
    /// partial fractions, so it checks them.
    pub fn frequency_response(&self, reaction: Reaction, s: Complex64) -> Complex64 {
        let n = self.states.len();
        let row = Self::row(reaction);
        let system = DMatrix::from_fn(n, n, |i, j| {
            let identity = if i == j { s } else { Complex64::new(0.0, 0.0) };
            identity - self.a[i][j]
        });
        let rhs = DVector::from_fn(n, |i, _| Complex64::new(self.b[i][0], 0.0));
        let x = system
            .lu()
            .solve(&rhs)
            .unwrap_or_else(|| DVector::from_element(n, Complex64::new(f64::NAN, 0.0)));
        let cx: Complex64 = (0..n).map(|i| x[i] * self.c[row][i]).sum();
        cx + self.d[row][0]
    }

    /// Finite transmission zeros of one output: eigenvalues of A − B D⁻¹ C (one input, one output, D ≠ 0).
    /// `None` where D = 0 (a zero has gone to infinity) or the QR iteration does not converge; the caller then falls
    /// back on the numerator polynomial ([`super::rational::RationalTf`]).
    pub fn zeros(&self, reaction: Reaction) -> Option<Vec<(f64, f64)>> {
        let n = self.states.len();
        let row = Self::row(reaction);
        let d = self.d[row][0];
        if d == 0.0 || n == 0 {
            return None;
        }
        let mut m = self.a_matrix();
        for i in 0..n {
            for j in 0..n {
                m[(i, j)] -= self.b[i][0] * self.c[row][j] / d;
            }
        }
        // nalgebra's `complex_eigenvalues` iterates without bound and can spin on exactly imaginary pairs (undamped
        // modes); `try_new` caps the iterations.
        let schur = nalgebra::linalg::Schur::try_new(m, f64::EPSILON, 1000 * n.max(10))?;
        let mut zeros: Vec<(f64, f64)> = schur
            .complex_eigenvalues()
            .iter()
            .map(|z| (z.re, z.im))
            .collect();
        zeros.sort_by(|p, q| p.1.abs().total_cmp(&q.1.abs()).then(p.1.total_cmp(&q.1)));
        Some(zeros)
    }

    /// A python-control script that builds this state space and prints its Bode data at the given frequencies.
    pub fn python_snippet(&self, omegas_rad_s: &[f64]) -> String {
        let matrix = |m: &[Vec<f64>]| {
            format!(
                "np.array([{}])",
                format_rows(m, ", ", "[", "]", ",\n              ")
            )
        };
        format!(
            "# Generated by slosh: the equivalent mechanical model as a state space.\n\
             # States: {states}\n# Input: {input}\n# Outputs: {outputs}\n\
             import numpy as np\nimport control\n\n\
             A = {a}\nB = {b}\nC = {c}\nD = {d}\n\
             sys = control.ss(A, B, C, D, states={state_list}, inputs=[{input_name}], outputs={output_list})\n\n\
             if __name__ == \"__main__\":\n    \
             omega = np.array([{omegas}])\n    \
             resp = sys(1j * omega)  # shape (outputs, inputs, frequencies)\n    \
             print(\"omega_rad_s,force_re,force_im,moment_re,moment_im\")\n    \
             for k, w in enumerate(omega):\n        \
             f, m = resp[0, 0, k], resp[1, 0, k]\n        \
             print(\",\".join(repr(float(x)) for x in (w, f.real, f.imag, m.real, m.imag)))\n",
            states = self.states.join(", "),
            input = self.input,
            outputs = self.outputs.join(", "),
            a = matrix(&self.a),
            b = matrix(&self.b),
            c = matrix(&self.c),
            d = matrix(&self.d),
            omegas = join_exact(omegas_rad_s, ", "),
            state_list = python_strings(&self.states),
            input_name = python_string(&self.input),
            output_list = python_strings(&self.outputs),
        )
    }

    /// A MATLAB / Octave script that builds this state space (Control System Toolbox `ss`).
    pub fn matlab_snippet(&self) -> String {
        let matrix = |m: &[Vec<f64>]| format!("[{}]", format_rows(m, " ", "", "", "; ...\n     "));
        format!(
            "% Generated by slosh: the equivalent mechanical model as a state space.\n\
             % States: {states}\n% Input: {input}\n% Outputs: {outputs}\n\
             A = {a};\nB = {b};\nC = {c};\nD = {d};\n\
             sys = ss(A, B, C, D, 'StateName', {state_names}, 'InputName', {input_names}, \
             'OutputName', {output_names});\n",
            states = self.states.join(", "),
            input = self.input,
            outputs = self.outputs.join(", "),
            a = matrix(&self.a),
            b = matrix(&self.b),
            c = matrix(&self.c),
            d = matrix(&self.d),
            state_names = matlab_strings(&self.states),
            input_names = matlab_strings(std::slice::from_ref(&self.input)),
            output_names = matlab_strings(&self.outputs),
        )
    }
}

/// A number in exponent form with every digit (`{:e}` prints the shortest string that reads back exactly); negative
/// zero is printed as `0e0` (a `-0e0` in a matrix reads as a sign where there is none).
pub fn exact_number(value: f64) -> String {
    // `+ 0.0` turns −0 into +0 and leaves every other value as it is.
    format!("{:e}", value + 0.0)
}

fn join_exact(values: &[f64], separator: &str) -> String {
    values
        .iter()
        .map(|&v| exact_number(v))
        .collect::<Vec<_>>()
        .join(separator)
}

/// A Python string literal: double-quoted, with backslash, quote and control characters escaped.
pub fn python_string(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 2);
    out.push('"');
    for c in text.chars() {
        match c {
            '\\' => out.push_str("\\\\"),
            '"' => out.push_str("\\\""),
            c if c.is_control() => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A Python list of string literals.
pub fn python_strings(names: &[String]) -> String {
    format!(
        "[{}]",
        names
            .iter()
            .map(|n| python_string(n))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// A MATLAB cell array of char vectors (a quote inside a name is doubled).
pub fn matlab_strings(names: &[String]) -> String {
    format!(
        "{{{}}}",
        names
            .iter()
            .map(|n| format!("'{}'", n.replace('\'', "''")))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// A matrix as rows of exact numbers, for the Python and MATLAB snippets (which differ only in punctuation).
pub fn format_rows(m: &[Vec<f64>], within: &str, open: &str, close: &str, between: &str) -> String {
    m.iter()
        .map(|row| format!("{open}{}{close}", join_exact(row, within)))
        .collect::<Vec<_>>()
        .join(between)
}
