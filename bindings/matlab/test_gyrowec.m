% SPDX-License-Identifier: BSD-3-Clause
% Octave test of the gyrowec MEX gateway (ctest: matlab_octave). Truths: the
% C example examples/auv_paper's printed pitch amplitude (its path in the
% environment variable GW_AUV_PAPER), the paper kernel's poles (roots of its
% denominator), and error ids carrying the gw_status name.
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
  K = zeros(size(om));
  for i = 1:numel(om)
    K(i) = model.C.' * ((1i * om(i) * eye(4) - model.A) \ model.B);
  end
  A = 4453.64 + imag(K) ./ om;
  B = real(K);
  fit = gyrowec_mex('fit_radiation', om, A, B, 4453.64, struct('order_max', 8, 'r2_min', 0.9999));
  assert(fit.order == 4);
  assert(fit.r2_added_mass > 0.9999 && fit.r2_damping > 0.9999);
  want = sort(roots([1 8.1557 26.2967 51.6648 34.5994]));
  got = sort(complex(fit.poles_re, fit.poles_im));
  assert(max(abs(got - want) ./ abs(want)) < 1e-4);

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
  printf('test_gyrowec: %s, pitch amplitude %.2f deg, fit order %d: all passed\n', gyrowec_mex('version'), amp, fit.order);
end
