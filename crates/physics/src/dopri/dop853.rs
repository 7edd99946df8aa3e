//! Dormand and Prince's 8(5,3) explicit Runge–Kutta method, DOP853 (Hairer, Nørsett & Wanner,
//! *Solving ODEs I*, II.5 and II.10; the coefficients of their code dop853.f, as scipy's
//! `dop853_coefficients` transcribes them): twelve stages, an 8th-order solution, and an error
//! estimate that combines the 5th- and 3rd-order embedded ones. At the tight tolerances of a
//! descent (1e-11) it takes a few times fewer steps than DOPRI5, each of twice the
//! evaluations. Dense output is, as for DOPRI5, one more step of the method from a node.

// The published digits are kept as printed (a double takes the nearest).
#![allow(clippy::excessive_precision)]

use super::{Method, State, Tolerance};

/// The nodes c_i of stages 1..12.
const C: [f64; 12] = [
    0.0,
    0.526001519587677318785587544488e-01,
    0.789002279381515978178381316732e-01,
    0.118350341907227396726757197510,
    0.281649658092772603273242802490,
    0.333333333333333333333333333333,
    0.25,
    0.307692307692307692307692307692,
    0.651282051282051282051282051282,
    0.6,
    0.857142857142857142857142857142,
    1.0,
];
/// The coupling coefficients a_ij (row i: stage i + 1 from stages 1..i), zero where the
/// method has none.
const A: [&[f64]; 11] = [
    &[5.26001519587677318785587544488e-2],
    &[
        1.97250569845378994544595329183e-2,
        5.91751709536136983633785987549e-2,
    ],
    &[
        2.95875854768068491816892993775e-2,
        0.0,
        8.87627564304205475450678981324e-2,
    ],
    &[
        2.41365134159266685502369798665e-1,
        0.0,
        -8.84549479328286085344864962717e-1,
        9.24834003261792003115737966543e-1,
    ],
    &[
        3.7037037037037037037037037037e-2,
        0.0,
        0.0,
        1.70828608729473871279604482173e-1,
        1.25467687566822425016691814123e-1,
    ],
    &[
        3.7109375e-2,
        0.0,
        0.0,
        1.70252211019544039314978060272e-1,
        6.02165389804559606850219397283e-2,
        -1.7578125e-2,
    ],
    &[
        3.70920001185047927108779319836e-2,
        0.0,
        0.0,
        1.70383925712239993810214054705e-1,
        1.07262030446373284651809199168e-1,
        -1.53194377486244017527936158236e-2,
        8.27378916381402288758473766002e-3,
    ],
    &[
        6.24110958716075717114429577812e-1,
        0.0,
        0.0,
        -3.36089262944694129406857109825,
        -8.68219346841726006818189891453e-1,
        2.75920996994467083049415600797e1,
        2.01540675504778934086186788979e1,
        -4.34898841810699588477366255144e1,
    ],
    &[
        4.77662536438264365890433908527e-1,
        0.0,
        0.0,
        -2.48811461997166764192642586468,
        -5.90290826836842996371446475743e-1,
        2.12300514481811942347288949897e1,
        1.52792336328824235832596922938e1,
        -3.32882109689848629194453265587e1,
        -2.03312017085086261358222928593e-2,
    ],
    &[
        -9.3714243008598732571704021658e-1,
        0.0,
        0.0,
        5.18637242884406370830023853209,
        1.09143734899672957818500254654,
        -8.14978701074692612513997267357,
        -1.85200656599969598641566180701e1,
        2.27394870993505042818970056734e1,
        2.49360555267965238987089396762,
        -3.0467644718982195003823669022,
    ],
    &[
        2.27331014751653820792359768449,
        0.0,
        0.0,
        -1.05344954667372501984066689879e1,
        -2.00087205822486249909675718444,
        -1.79589318631187989172765950534e1,
        2.79488845294199600508499808837e1,
        -2.85899827713502369474065508674,
        -8.87285693353062954433549289258,
        1.23605671757943030647266201528e1,
        6.43392746015763530355970484046e-1,
    ],
];
/// The weights b_i of the 8th-order solution.
const B: [f64; 12] = [
    5.42937341165687622380535766363e-2,
    0.0,
    0.0,
    0.0,
    0.0,
    4.45031289275240888144113950566,
    1.89151789931450038304281599044,
    -5.8012039600105847814672114227,
    3.1116436695781989440891606237e-1,
    -1.52160949662516078556178806805e-1,
    2.01365400804030348374776537501e-1,
    4.47106157277725905176885569043e-2,
];
/// The 5th-order error estimator's weights (b - b̂5).
const E5: [f64; 12] = [
    0.1312004499419488073250102996e-1,
    0.0,
    0.0,
    0.0,
    0.0,
    -0.1225156446376204440720569753e+1,
    -0.4957589496572501915214079952,
    0.1664377182454986536961530415e+1,
    -0.3503288487499736816886487290,
    0.3341791187130174790297318841,
    0.8192320648511571246570742613e-1,
    -0.2235530786388629525884427845e-1,
];
/// The 3rd-order estimator: b less these weights at stages 1, 9 and 12.
const BHH: [(usize, f64); 3] = [
    (0, 0.244094488188976377952755905512),
    (8, 0.733846688281611857341361741547),
    (11, 0.220588235294117647058823529412e-1),
];

/// DOP853.
#[derive(Clone, Copy, Debug)]
pub struct Dop853;

/// The twelve stages of a step of size `h` from (`t`, `y`) with slope `k1` = f(t, y).
fn stages<const N: usize, F: Fn(f64, &State<N>) -> State<N>>(
    f: &F,
    t: f64,
    y: &State<N>,
    k1: &State<N>,
    h: f64,
) -> [State<N>; 12] {
    let mut k = [[0.0; N]; 12];
    k[0] = *k1;
    for (i, a) in A.iter().enumerate() {
        let yi = combine(y, h, a, &k);
        k[i + 1] = f(t + C[i + 1] * h, &yi);
    }
    k
}

/// Σ w_j·k_j\[c\] over the weights given.
fn sum<const N: usize>(w: &[f64], k: &[State<N>; 12], c: usize) -> f64 {
    w.iter().zip(k).map(|(w, k)| w * k[c]).sum()
}

/// y + h·Σ w_j·k_j over the weights given.
fn combine<const N: usize>(y: &State<N>, h: f64, w: &[f64], k: &[State<N>; 12]) -> State<N> {
    let mut out = *y;
    for (c, o) in out.iter_mut().enumerate() {
        *o += h * sum(w, k, c);
    }
    out
}

impl Method for Dop853 {
    fn attempt<const N: usize, F: Fn(f64, &State<N>) -> State<N>>(
        f: &F,
        t: f64,
        y: &State<N>,
        dy: &State<N>,
        h: f64,
        tol: &Tolerance<N>,
    ) -> (State<N>, State<N>, f64) {
        let k = stages(f, t, y, dy, h);
        let y_new = combine(y, h, &B, &k);
        // II.10: err = |h|·‖e5‖² / sqrt(N·(‖e5‖² + 0.01·‖e3‖²)), each component scaled
        let (mut e5, mut e3) = (0.0, 0.0);
        for c in 0..N {
            let sc = tol.atol[c] + tol.rtol * y[c].abs().max(y_new[c].abs());
            let d3 = BHH
                .iter()
                .fold(sum(&B, &k, c), |s, &(j, w)| s - w * k[j][c]);
            e5 += (sum(&E5, &k, c) / sc).powi(2);
            e3 += (d3 / sc).powi(2);
        }
        let deno = e5 + 0.01 * e3;
        let err = if deno > 0.0 {
            h.abs() * e5 / (N as f64 * deno).sqrt()
        } else {
            0.0
        };
        (y_new, f(t + h, &y_new), err * err)
    }

    fn factor(err2: f64, lo: f64, hi: f64) -> f64 {
        // 0.9·err^(-1/8): the error estimate is of order 8 in h (II.10)
        if err2 > 0.0 {
            (0.9 * err2.powf(-1.0 / 16.0)).clamp(lo, hi)
        } else {
            hi
        }
    }

    fn advance<const N: usize, F: Fn(f64, &State<N>) -> State<N>>(
        f: &F,
        t: f64,
        y: &State<N>,
        dy: &State<N>,
        h: f64,
    ) -> State<N> {
        combine(y, h, &B, &stages(f, t, y, dy, h))
    }
}

#[cfg(test)]
mod tests;
