% SPDX-License-Identifier: BSD-3-Clause
% Octave test of the gyrowec MEX gateway (ctest: matlab_octave). Truths: the
% C example examples/auv_paper's printed pitch amplitude (its path in the
% environment variable GW_AUV_PAPER), the paper kernel's poles (roots of its
% denominator), energy balances, the drag's dissipation against the integral
% of b_q |pitch'|^3 of the returned samples, the six-DOF body with a pitch
% mask against the pitch-only vehicle (drag included), the Kramers-Kronig
% relation of a causal kernel's data and of a bump on its B, and error ids
% carrying the gw_status name.
function test_gyrowec()
  p = gyrowec_paper_case();
  out = gyrowec_mex('simulate', p, 200, 1);
  assert(numel(out.t) == 20001);
  assert(abs(out.t(end) - 200) < 1e-9);
  nwin = floor(20 * 2 * pi / 4.31 / 0.01 + 0.5);
  w = (20001 - nwin + 1):20001;
  amp = 0.5 * (max(out.pitch(w)) - min(out.pitch(w))) * 180 / pi;
  exe = getenv('GW_AUV_PAPER');
  if ~isempty(exe)
    % a folder of its own, removed again: nothing is left in the system's temporary directory
    d = tempname();
    [rc, text] = system(sprintf('"%s" --out "%s"', exe, d));
    if exist(d, 'dir')
      if exist('confirm_recursive_rmdir')
        confirm_recursive_rmdir(false);
      end
      rmdir(d, 's');
    end
    assert(~exist(d, 'dir'));
    assert(rc == 0);
    line = regexp(text, 'pitch amplitude, with gyro +deg +6\.65 +([0-9.]+)', 'tokens', 'once');
    assert(~isempty(line), 'C example table not found');
    assert(strcmp(strtrim(sprintf('%12.2f', amp)), line{1}), sprintf('%g vs %s', amp, line{1}));
  else
    assert(abs(amp - 6.80) < 0.005);
  end
  % energy balance of the run closes (docs/physics.md section 5)
  res = out.excitation_work(end) + out.motor_work(end) - (out.mechanical_energy(end) - out.mechanical_energy(1)) ...
        - out.pto_energy(end) - out.radiated_energy(end) - out.damping_loss(end);
  assert(abs(res) / out.excitation_work(end) < 1e-6);
  % every = 10 gives every 10th sample of the same run
  out10 = gyrowec_mex('simulate', p, 20, 10);
  assert(isequal(out10.pitch, out.pitch(1:10:2001)));

  % radiation fit of the paper kernel's data recovers its poles
  model = gyrowec_mex('radiation_from_tf', [6.3731e04 1.4265e05 9.8207e04 0], [1 8.1557 26.2967 51.6648 34.5994], 4453.64);
  om = linspace(0.2, 8, 80)';
  K = kernel_of(model, om);
  A = 4453.64 + imag(K) ./ om;
  B = real(K);
  fit = gyrowec_mex('fit_radiation', om, A, B, 4453.64, struct('order_max', 8, 'r2_min', 0.9999));
  assert(fit.order == 4);
  assert(fit.r2_added_mass > 0.9999 && fit.r2_damping > 0.9999);
  want = sort(roots([1 8.1557 26.2967 51.6648 34.5994]));
  got = sort(complex(fit.poles_re, fit.poles_im));
  assert(max(abs(got - want) ./ abs(want)) < 1e-4);

  % the data's Kramers-Kronig check: the paper kernel's A, B are a causal pair
  % (residual of the grid's O(h^2), A_inf recovered); a Gaussian bump of 5 %
  % of max|K| on B alone is found where its closed form puts the largest
  % residual, 0.924 widths from its centre, with about 0.61 of its height
  oc = 0.0125 * (1:1600)';
  Kc = kernel_of(model, oc);
  Ac = 4453.64 + imag(Kc) ./ oc;
  Bc = real(Kc);
  kk = gyrowec_mex('radiation_causality', oc, Ac, Bc, struct('omega_max', 10));
  band = oc <= 10;
  assert(kk.points == sum(band) && kk.omega_min == oc(1) && kk.omega_max == max(oc(band)));
  assert(all(isnan(kk.residual(~band))) && all(isfinite(kk.residual(band))));
  assert(kk.residual_max < 1e-4, sprintf('causal residual %g', kk.residual_max));
  assert(abs(kk.a_inf / 4453.64 - 1) < 1e-4);
  [emax, k] = max(abs(kk.residual(band)));
  assert(abs(emax / kk.scale / kk.residual_max - 1) < 1e-12 && kk.omega_at_max == oc(k));
  assert(abs(kk.scale / max(abs(Bc(band) + 1i * oc(band) .* (Ac(band) - kk.a_inf))) - 1) < 1e-12);
  assert(kk.tail_b == Bc(end));
  beta = 0.05 * kk.scale;
  kb = gyrowec_mex('radiation_causality', oc, Ac, Bc + beta * exp(-((oc - 2) / 0.15) .^ 2), ...
                   struct('omega_min', 0, 'omega_max', 10));
  assert(abs(abs(kb.omega_at_max - 2) - 0.924 * 0.15) < 0.1 * 0.15, sprintf('bump found at %g', kb.omega_at_max));
  assert(kb.residual_max * kb.scale > 0.60 * beta && kb.residual_max * kb.scale < 0.70 * beta);
  kw = gyrowec_mex('radiation_causality', oc, Ac, Bc);   % no band: every point
  assert(kw.points == numel(oc) && all(isfinite(kw.residual)));
  try
    gyrowec_mex('radiation_causality', oc, Ac, Bc, struct('omega_min', 3, 'omega_max', 2));
    error('no error');
  catch err
    assert(strcmp(err.identifier, 'gyrowec:GW_EINVAL'), err.identifier);
  end
  try
    gyrowec_mex('radiation_causality', oc, Ac, Bc, struct('omega_min', 1, 'omega_max', 1.03));
    error('no error');
  catch err
    assert(strcmp(err.identifier, 'gyrowec:GW_ESIZE'), err.identifier);
  end

  % errors carry the status
  bad = p;
  bad.hull.inertia = -1;
  try
    gyrowec_mex('simulate', bad, 1, 1);
    error('no error');
  catch err
    assert(strcmp(err.identifier, 'gyrowec:GW_EINVAL'), err.identifier);
  end
  try
    gyrowec_mex('fit_radiation', om, A, B .* (1 + 0.2 * sin(7 * om)), 4453.64, struct('order_max', 3, 'r2_min', 0.999999));
    error('no error');
  catch err
    assert(strcmp(err.identifier, 'gyrowec:GW_ENOCONV'), err.identifier);
    assert(~isempty(strfind(err.message, 'log:')));
  end
  try
    gyrowec_mex('no_such_command');
    error('no error');
  catch err
    assert(strcmp(err.identifier, 'gyrowec:usage'));
  end
  % the PTO law: the default fields change nothing
  q = p;
  q.pto = struct('stiffness', 57.02, 'damping', 40, 'spring', 'linear', 'reactive', 0, 'power_max', 0, ...
                 'limit_onset', 0, 'limit_inv_span', 0, 'limit_gain', 0);
  o2 = gyrowec_mex('simulate', q, 20, 1);
  assert(isequal(o2.pitch, out.pitch(1:2001)) && isequal(o2.pto_energy, out.pto_energy(1:2001)));
  % limiting damping (onset 0.3 rad, L = 0.5 rad, gain 4) holds the gimbal
  % well inside the 1.35 rad it swings to without
  q.pto = struct('stiffness', 57.02, 'damping', 40, 'limit_onset', 0.3, 'limit_inv_span', 5, 'limit_gain', 4);
  o2 = gyrowec_mex('simulate', q, 60, 1);
  assert(max(abs(out.precession(1:6001))) > 1.3 && max(abs(o2.precession)) < 0.7);
  % a sine spring with reactive (negative) damping and ratings, gimbal end
  % stops at 1.2 rad: the PTO feeds energy in on balance (c < 0), which the
  % energy balance accounts for to RK4 accuracy
  q = p;
  q.gyro.precession_limit = 1.2;
  reactive_law = struct('stiffness', 57.02, 'damping', -2, 'spring', 'sine', 'reactive', 1, 'torque_max', 900, ...
                        'power_max', 2500);
  q.pto = reactive_law;
  o3 = gyrowec_mex('simulate', q, 30, 1);
  assert(o3.pto_energy(end) < 0 && out.pto_energy(3001) > 0);
  assert(max(abs(o3.precession)) < 1.4);
  res = o3.excitation_work(end) + o3.motor_work(end) - (o3.mechanical_energy(end) - o3.mechanical_energy(1)) ...
        - o3.pto_energy(end) - o3.radiated_energy(end) - o3.damping_loss(end);
  assert(abs(res) / o3.excitation_work(end) < 1e-6);
  % losses and an end stop: the balance still closes; the bearing friction is supplied by the motor
  q = p;
  q.gyro.precession_limit = 0.25;
  q.endstop = struct('stiffness', 2e4, 'damping', 0.3);
  q.losses = struct('generator_efficiency', 0.9, 'bearing_viscous', 0.002, 'bearing_coulomb', 0.05);
  o4 = gyrowec_mex('simulate', q, 30, 1);
  q.losses = [];
  o5 = gyrowec_mex('simulate', q, 30, 1);
  assert(o4.motor_work(end) > o5.motor_work(end));
  assert(max(abs(o4.precession)) < 0.35);
  res = o4.excitation_work(end) + o4.motor_work(end) - (o4.mechanical_energy(end) - o4.mechanical_energy(1)) ...
        - o4.pto_energy(end) - o4.radiated_energy(end) - o4.damping_loss(end);
  assert(abs(res) / o4.excitation_work(end) < 1e-6);
  % the reason reaches the error message
  q = p;
  q.pto.damping = -3;
  try
    gyrowec_mex('simulate', q, 1, 1);
    error('no error');
  catch err
    assert(strcmp(err.identifier, 'gyrowec:GW_EINVAL'), err.identifier);
    assert(~isempty(strfind(err.message, 'reactive')), err.message);
    % the library's field and reason (gw_pto_law_check_reason), its law. shown as p.pto.
    assert(~isempty(strfind(err.message, 'p.pto.damping: must be >= 0 unless p.pto.reactive = 1')), err.message);
  end
  % the limiting damping told by its angle L (limit_inv_span derived) equals the span given by hand
  q = p;
  q.pto.limit_onset = 0.1;
  q.pto.limit_gain = 20;
  q.pto.limit_inv_span = 1 / (0.15 - 0.1);
  oh = gyrowec_mex('simulate', q, 300, 1);
  q.pto = rmfield(q.pto, 'limit_inv_span');
  q.pto.limit_angle = 0.15;
  ol = gyrowec_mex('simulate', q, 300, 1);
  assert(isequal(oh.precession, ol.precession) && isequal(oh.pto_energy, ol.pto_energy));
  q.pto.limit_angle = 0.05; % L <= x0: refused, named
  try
    gyrowec_mex('simulate', q, 1, 1);
    error('no error');
  catch err
    assert(~isempty(strfind(err.message, 'p.pto.limit_angle: must be > p.pto.limit_onset')), err.message);
  end

  % the six-DOF body with the pitch mask and one identity-mounted unit is
  % the pitch-only vehicle (the sine spring and reactive law included)
  b.dt = 0.01;
  M = zeros(6); M(5, 5) = 5418; Ai = zeros(6); Ai(5, 5) = 4453.64; G = zeros(6); G(5, 5) = 176604;
  n = numel(p.hull.radiation.B);
  Bm = zeros(n, 6); Bm(:, 5) = p.hull.radiation.B;
  Cm = zeros(6, n); Cm(5, :) = p.hull.radiation.C(:).';
  b.body = struct('dof_mask', 16, 'mass', M, 'a_inf', Ai, 'restoring', G, 'damping', zeros(6), ...
                  'radiation', struct('A', p.hull.radiation.A, 'B', Bm, 'C', Cm));
  u = p.gyro;
  u.precession_limit = 1.2;
  u.mount = eye(3);
  u.pto = reactive_law;
  b.units = u;
  b.wave = struct('omega', 4.31, 'amplitude', [0 0 0 0 9434 0], 'phase', [0 0 0 0 -pi / 2 0]);
  ob = gyrowec_mex('simulate_body', b, 30, 1);
  assert(isequal(size(ob.x), [3001 6]) && isequal(size(ob.moment_on_hull), [3001 3]));
  rel = @(a, r) max(abs(a - r)) / max(abs(r));
  assert(rel(ob.x(:, 5), o3.pitch) < 1e-11, sprintf('pitch %g', rel(ob.x(:, 5), o3.pitch)));
  assert(rel(ob.precession, o3.precession) < 1e-11, sprintf('precession %g', rel(ob.precession, o3.precession)));
  assert(rel(ob.pto_energy, o3.pto_energy) < 1e-11);
  assert(all(all(ob.x(:, [1 2 3 4 6]) == 0)));
  printf('body (pitch mask) vs pitch-only: pitch %.2g, precession %.2g relative\n', rel(ob.x(:, 5), o3.pitch), rel(ob.precession, o3.precession));
  % per-unit bearing losses (the v0.3 body parity: this library has it, so the
  % gateway must take them however it was built, e.g. by hand as docs/embedding.md
  % section 9 says, without -D flags)
  bl = b;
  bl.units.losses = struct('bearing_viscous', 0.002, 'bearing_coulomb', 0.05);
  ol = gyrowec_mex('simulate_body', bl, 10, 1);
  assert(ol.friction_loss(end) > 0 && ob.friction_loss(1001) == 0);
  assert(ol.motor_work(end) > ob.motor_work(1001));
  % quadratic drag (p.quadratic_damping): the balance closes with drag_loss and
  % not without; drag_loss is the integral of b_q |pitch'|^3 of the samples
  % (composite Simpson over every step: 1e-4); drag lowers the pitch
  assert(all(out.drag_loss == 0));
  q = p;
  q.gyro.precession_limit = 1.2;
  q.pto = reactive_law;
  q.quadratic_damping = 2e4;
  o6 = gyrowec_mex('simulate', q, 30, 1);
  res = o6.excitation_work(end) + o6.motor_work(end) - (o6.mechanical_energy(end) - o6.mechanical_energy(1)) ...
        - o6.pto_energy(end) - o6.radiated_energy(end) - o6.damping_loss(end) - o6.drag_loss(end);
  assert(abs(res) / o6.excitation_work(end) < 1e-6);
  assert(abs(res + o6.drag_loss(end)) > 1e3 * abs(res));
  wts = 2 * ones(3001, 1); wts(2:2:end) = 4; wts([1 end]) = 1;
  simpson = 0.01 / 3 * sum(wts .* 2e4 .* abs(o6.pitch_rate) .^ 3);
  assert(abs(o6.drag_loss(end) / simpson - 1) < 1e-4, sprintf('drag_loss %g vs %g', o6.drag_loss(end), simpson));
  assert(max(abs(o6.pitch)) < max(abs(o3.pitch)));
  % the body with the pitch mask and the same drag (a negative entry of an
  % inactive DOF is ignored, as the C API does) is the pitch-only vehicle
  bd = b;
  bd.quadratic_damping = [-1 0 0 0 2e4 0];
  obd = gyrowec_mex('simulate_body', bd, 30, 1);
  assert(rel(obd.x(:, 5), o6.pitch) < 1e-11, sprintf('pitch with drag %g', rel(obd.x(:, 5), o6.pitch)));
  assert(rel(obd.drag_loss, o6.drag_loss) < 1e-11, sprintf('drag_loss %g', rel(obd.drag_loss, o6.drag_loss)));
  res = obd.excitation_work(end) + obd.external_work(end) + obd.motor_work(end) ...
        - (obd.mechanical_energy(end) - obd.mechanical_energy(1)) - obd.pto_energy(end) - obd.radiated_energy(end) ...
        - obd.damping_loss(end) - obd.restoring_work(end) - obd.endstop_loss(end) - obd.friction_loss(end) ...
        - obd.drag_loss(end);
  assert(abs(res) / obd.excitation_work(end) < 1e-6);
  printf('drag: drag_loss %.6g J (Simpson %.6g), body vs pitch-only %.2g relative\n', o6.drag_loss(end), simpson, ...
         rel(obd.drag_loss, o6.drag_loss));
  % refused: a negative drag (the reason in the message)
  q.quadratic_damping = -1;
  try
    gyrowec_mex('simulate', q, 1, 1);
    error('no error');
  catch err
    assert(strcmp(err.identifier, 'gyrowec:GW_EINVAL'), err.identifier);
    assert(~isempty(strfind(err.message, 'p.quadratic_damping')), err.message);
  end
  bd.quadratic_damping = [0 0 0 0 -1 0];
  try
    gyrowec_mex('simulate_body', bd, 1, 1);
    error('no error');
  catch err
    assert(strcmp(err.identifier, 'gyrowec:GW_EINVAL'), err.identifier);
    assert(~isempty(strfind(err.message, 'p.quadratic_damping')), err.message);
  end
  bd.quadratic_damping = [1 2 3];
  try
    gyrowec_mex('simulate_body', bd, 1, 1);
    error('no error');
  catch err
    assert(strcmp(err.identifier, 'gyrowec:usage'), err.identifier);
  end
  b.units.pto.damping = -1;
  b.units.pto.reactive = 0;
  try
    gyrowec_mex('simulate_body', b, 1, 1);
    error('no error');
  catch err
    assert(strcmp(err.identifier, 'gyrowec:GW_EINVAL'), err.identifier);
    assert(~isempty(strfind(err.message, 'p.units(1).pto.damping')), err.message);
  end

  printf('test_gyrowec: %s, pitch amplitude %.2f deg, fit order %d, causality residual %.3g (causal) %.3g (bump at %.4g rad/s): all passed\n', ...
         gyrowec_mex('version'), amp, fit.order, kk.residual_max, kb.residual_max, kb.omega_at_max);
end

% K(j w) = C' (j w I - A)^-1 B of a state-space radiation model at each w
function K = kernel_of(model, om)
  K = zeros(size(om));
  n = size(model.A, 1);
  for i = 1:numel(om)
    K(i) = model.C.' * ((1i * om(i) * eye(n) - model.A) \ model.B);
  end
end
