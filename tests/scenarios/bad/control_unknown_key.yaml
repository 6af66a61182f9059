# expect: control_unknown_key\.yaml:6:5: key 'control\.lateral\.kq': unknown key \(allowed keys: kp, ki, kd\)
name: control_unknown_key
town: town01
control:
  lateral:
    kq: 2.0
