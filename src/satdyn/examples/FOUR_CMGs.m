% FOUR_CMGs.m -- a platform with a pyramid of four identical CMGs (SDT user
% guide, section 3.7). Each CMG is described by dataCMG.m; its fork turns on a
% revolute joint (the gimbal, about z_a) tilted 60 degrees from the platform's
% Z axis, and the spin axes are horizontal and cancel at the nominal angles.
% CMGs 1-2 face each other on X, 3-4 on Y; within each pair the gimbal axes
% have opposite senses (one points up, the other down).
% Data fitted to the guide's listing of section 3.7 by
% scripts/fit_four_cmgs.py (not the original SDT data, which are not public);
% see docs/examples.md for what each printed number fixes.
%
% The global variable angles (4x1, deg) is the configuration of the precession
% (gimbal) axes; the nominal configuration when the caller sets none:
%   >> global angles; angles = [10;20;-5;-25]; mod = main('FOUR_CMGs');
%   satdyn.sdt.main('FOUR_CMGs', angles=[10, 20, -5, -25])
%   satdyn model FOUR_CMGs.m --set angles=[10,20,-5,-25]
global angles
if isempty(angles), angles = [0; 0; 0; 0]; end
fprintf('Angular configuration:'); fprintf(' %g', angles); fprintf('\n');

MB.Name = 'Platform';
MB.cg = [0; 0; 0];
MB.m = 20;
MB.Ixx = 4.996369; MB.Iyy = 4.996369; MB.Izz = 9.97964;
MB.Ixy = 0; MB.Ixz = -0.005014809; MB.Iyz = -0.005014809;

beta = 60*pi/180;        % tilt of the gimbal axes from Z
cb = cos(beta); sb = sin(beta);
nappend = 4;

SA{1}.Name = 'CMG #1';
SA{1}.P = [0.25; 0; 0];      % on +X
SA{1}.TM = [0 cb sb; -1 0 0; 0 -sb cb];  % x_a: spin axis at 0 deg, z_a: gimbal axis (up)
SA{1}.pivot = 1;
SA{1}.pivotdir = [0; 0; 1];
SA{1}.angle = angles(1);
SA{1}.filename = 'dataCMG';

SA{2}.Name = 'CMG #2';
SA{2}.P = [-0.25; 0; 0];      % on -X
SA{2}.TM = [0 cb sb; 1 0 0; 0 sb -cb];  % x_a: spin axis at 0 deg, z_a: gimbal axis (down)
SA{2}.pivot = 1;
SA{2}.pivotdir = [0; 0; 1];
SA{2}.angle = angles(2);
SA{2}.filename = 'dataCMG';

SA{3}.Name = 'CMG #3';
SA{3}.P = [0; 0.25; 0];      % on +Y
SA{3}.TM = [1 0 0; 0 cb sb; 0 -sb cb];  % x_a: spin axis at 0 deg, z_a: gimbal axis (up)
SA{3}.pivot = 1;
SA{3}.pivotdir = [0; 0; 1];
SA{3}.angle = angles(3);
SA{3}.filename = 'dataCMG';

SA{4}.Name = 'CMG #4';
SA{4}.P = [0; -0.25; 0];      % on -Y
SA{4}.TM = [-1 0 0; 0 cb sb; 0 sb -cb];  % x_a: spin axis at 0 deg, z_a: gimbal axis (down)
SA{4}.pivot = 1;
SA{4}.pivotdir = [0; 0; 1];
SA{4}.angle = angles(4);
SA{4}.filename = 'dataCMG';
