% dataCMG.m -- one control moment gyro: a fork (the gimbal) carrying a
% spinning top whose spin axis z_w is the fork's x axis (guide, Figure 2.9).
% Used four times by FOUR_CMGs.m. The inertia about the gimbal axis is
% J_g = MB.Izz + SA{1}.Ixx = 0.001000949 kg m^2, the momentum
% h = SA{1}.Izz * SA{1}.omega = 5.000027 N m s.
% Data fitted to the guide's listing of section 3.7 by
% scripts/fit_four_cmgs.py (not the original SDT data, which are not public);
% see docs/examples.md for what each printed number fixes.
MB.Name = 'Gimbal';
MB.cg = [0; 0; 0];
MB.m = 1.5;
MB.Ixx = 0.0006; MB.Iyy = 0.0006; MB.Izz = 0.0003002847;
MB.Ixy = 0; MB.Ixz = 0; MB.Iyz = 0;

nappend = 1;
SA{1}.Name = 'Wheel';
SA{1}.P = [0; 0; 0];
SA{1}.TM = [0 0 1; 0 1 0; -1 0 0];   % z_w along the fork's x axis
SA{1}.pivot = 0;
SA{1}.cg = [0; 0; 0];
SA{1}.omega = 3964.513;               % spin rate (rad/s)
SA{1}.m = 1;
SA{1}.Ixx = 0.0007006643;               % radial inertia I_r (kg m^2)
SA{1}.Izz = 0.001261196;               % spin inertia I_w (kg m^2)
SA{1}.flex = 0;
