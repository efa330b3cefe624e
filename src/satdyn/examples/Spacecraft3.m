% Spacecraft3.m -- the assembly of Spacecraft2.m, with the solar array
% described in its own data file, APPENDAGE1.m (Satellite Dynamics Toolbox user
% guide, section 3.5, remark). Data fitted by scripts/fit_spacecraft1.py, not the
% original toolbox's; the model is exactly that of Spacecraft2.m.

MB.Name = 'Platform';
MB.cg = [0.3245; 0.0645; 0];      % [OB] in (O,X,Y,Z) (m)
MB.m = 100;                       % mass (kg)
MB.Ixx = 38.25; MB.Iyy = 54.34; MB.Izz = 71.76; % inertia at B (kg m^2)
MB.Ixy = -20.3; MB.Ixz = -8.16; MB.Iyz = 7.778;

nappend = 2;

% Solar array: described by APPENDAGE1.m (its yoke and flexible panel), on a
% revolute joint about z_a tilted by 10 degrees, as in Spacecraft2.m.
SA{1}.Name = 'Solar Array';
SA{1}.P = [0; 1; 0];              % anchoring point in (O,X,Y,Z) (m)
SA{1}.TM = [0 -1 0; 1 0 0; 0 0 1];% columns: x_a, y_a, z_a in (X,Y,Z)
SA{1}.pivot = 1;                  % revolute joint at P
SA{1}.pivotdir = [0; 0; 1];       % about z_a
SA{1}.angle = 10;                 % tilt (deg)
SA{1}.filename = 'APPENDAGE1';    % fields cg ... z come from the file

% Antenna: spans y_a over 2 m, y_a along -Y of the platform.
SA{2}.Name = 'Antenna';
SA{2}.P = [0; -1; 0];
SA{2}.TM = [-1 0 0; 0 -1 0; 0 0 1];
SA{2}.pivot = 0;
SA{2}.cg = [0; 1; 0];
SA{2}.m = 20;
SA{2}.Ixx = 8.896; SA{2}.Iyy = 11.72; SA{2}.Izz = 15.8;
SA{2}.Ixy = 0; SA{2}.Ixz = 0; SA{2}.Iyz = 0;
SA{2}.flex = 2;
SA{2}.L = [-0.349  0.013 -0.287  2.078  0.392 -1.619; % bending in z_a
            2.064  0.225 -1.198 -1.984 -1.406 -4.394; % bending in x_a
                0      0      0      0  0.806      0]; % torsion about y_a
SA{2}.wi = [8 15 20];
SA{2}.z = [0.005 0.005 0.005];
