% SpaceRoboticArm.m -- a space vehicle fitted with a 6-degree-of-freedom rigid
% manipulator of high aspect ratio (Satellite Dynamics Toolbox user guide,
% section 3.8). Each link k is described by Segmentk.m, whose main body is the
% link and whose appendage is the next segment, on a revolute joint.
% Data fitted by scripts/fit_space_robotic_arm.py, not the original toolbox's:
% at config = [0 30 120 0 0 0] the 12x12 model d, the total mass (1400 kg) and
% TotalCg are those the guide prints.
%
% The global variable config (1x6, deg) sets the angles of the six joints; the
% configuration [0 30 120 0 0 0] when the caller sets none:
%   >> global config; config = [0 0 90 0 45 0]; mod = main('SpaceRoboticArm');
%   satdyn.sdt.main('SpaceRoboticArm', config=[0, 0, 90, 0, 45, 0])
global config
if isempty(config), config = [0 30 120 0 0 0]; end
disp(['Angular configuration: ' num2str(config, '%g  ')])

MB.Name = 'Main_body';
MB.cg = [1.341477869e-06; -0.000170826491; 0.0696154836];   % [OB] in (O,X,Y,Z) (m)
MB.m = 1058.61381;
MB.Ixx = 764.2649565; MB.Iyy = 750.8156881; MB.Izz = 667.2161067;
MB.Ixy = 0.01752396805; MB.Ixz = -0.00124888426; MB.Iyz = 0.9051697311;

nappend = 1;
% The arm: Segment1.m describes link 1 and, through its sub-files, the rest.
SA{1}.Name = 'Link#1';
SA{1}.P = [-6.03402e-06; 0.000365652; 1.27455];   % shoulder, above the main body's centre of mass
SA{1}.TM = eye(3);
SA{1}.pivot = 1;                  % shoulder yaw, about z_a (+Z)
SA{1}.pivotdir = [0; 0; 1];
SA{1}.angle = config(1);
SA{1}.filename = 'Segment1';
