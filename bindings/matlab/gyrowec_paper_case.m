% SPDX-License-Identifier: BSD-3-Clause
function p = gyrowec_paper_case()
% GYROWEC_PAPER_CASE  The seed paper's AUV case as a gyrowec_mex('simulate') struct.
%   Hull I55 = 5418 kg m^2, A_inf = 4453.64 kg m^2, G = 176604 N m/rad,
%   radiation: the paper's Eq. 19 kernel realised by gyrowec; gyro J = 3.07,
%   I = 1.53 kg m^2 held at 2400 rpm (FULL model); PTO k = 57.02, c = 40;
%   excitation 9434 sin(4.31 t) N m; dt = 0.01 s.
  fit = gyrowec_mex('radiation_from_tf', [6.3731e04 1.4265e05 9.8207e04 0], ...
                    [1 8.1557 26.2967 51.6648 34.5994], 4453.64);
  p.dt = 0.01;
  p.hull = struct('inertia', 5418, 'a_inf', 4453.64, 'restoring', 176604, 'linear_damping', 0, ...
                  'radiation', struct('A', fit.A, 'B', fit.B, 'C', fit.C));
  p.gyro = struct('spin_inertia', 3.07, 'transverse_inertia', 1.53, 'spin_speed', 2400 * 2 * pi / 60, ...
                  'model', 0, 'spin_mode', 0);
  p.pto = struct('stiffness', 57.02, 'damping', 40);
  p.wave = [9434, 4.31, -pi / 2];
end
