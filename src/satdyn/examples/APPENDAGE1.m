% APPENDAGE1.m -- the solar array of Spacecraft3.m (and Spacecraft4.m) described
% in its own data file (SDT user guide, section 3.5, remark; Table 3.2, line 7).
% Data fitted by scripts/fit_spacecraft1.py, not the original toolbox's.
%
% A data file describes a rigid main body (MB) and its appendages, and a flexible
% body cannot be a main body: the array is split into its rigid root -- the yoke
% and drive, MB -- and the flexible panel SA{1} clamped on it at the hinge P.
% The yoke takes 5 kg of the 50 kg array; the panel keeps the modal data of
% Spacecraft2.m's array (L_P at the same point P), and masses, centres of mass and
% inertias add up to that array's, so that Spacecraft3.m gives exactly the model
% of Spacecraft2.m. Frame: the array frame R_a of the file that names APPENDAGE1,
% from P.

MB.Name = 'Yoke';
MB.cg = [0.1; 0; 0];              % [PB] in R_a (m)
MB.m = 5;                         % kg
MB.Ixx = 0.05; MB.Iyy = 0.05; MB.Izz = 0.05;   % at its centre of mass (kg m^2)
MB.Ixy = 0; MB.Ixz = 0; MB.Iyz = 0;

nappend = 1;

% The flexible panel, clamped on the yoke at the hinge.
SA{1}.Name = 'Panel';
SA{1}.P = [0; 0; 0];
SA{1}.TM = eye(3);
SA{1}.pivot = 0;
SA{1}.cg = [1.1; 0; 0];           % 45 kg at 1.1 m + 5 kg at 0.1 m = 50 kg at 1 m
SA{1}.m = 45;
% with the yoke, the inertia of Spacecraft2's array at its cg: [11.95 22.55 22.38]
SA{1}.Ixx = 11.9; SA{1}.Iyy = 18; SA{1}.Izz = 17.83;
SA{1}.Ixy = 0; SA{1}.Ixz = 0; SA{1}.Iyz = 0;
SA{1}.flex = 2;                   % participation factors given at P
SA{1}.L = [-1.063 -1.244  2.996  0.247 -4.698 -0.332; % out-of-plane bending
             0.74  3.093  1.357  0.781 -3.384  5.234; % in-plane bending
                0      0      0  2.291      0      0]; % torsion about x_a
SA{1}.wi = [8 15 20];             % rad/s
SA{1}.z = [0.005 0.005 0.005];
