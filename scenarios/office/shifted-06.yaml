format: mllm-search.scenario/1
id: office-shifted-06
title: A network engineer leaves his desk to fix a meeting room computer before a remote interview
environment: office
schedule_type: shifted
start_time: "14:30"
time_limit_min: 45
robot_start: {region: cubicles_east}
query: >-
  Find Lucas Moreau, the network engineer in a navy polo shirt with a laptop and a badge clip,
  and ask him for the new guest Wi-Fi password.
target:
  name: Lucas Moreau
  appearance: {role: engineer, clothing: navy polo shirt, accessories: [laptop, badge clip]}
  itinerary:
    - {region: open_cubicles, from: "13:00", to: "14:08", activity: desk work, near: computer}
    - {region: meeting_rooms_north, from: "14:12", to: "14:55", activity: debugging the meeting room computer, near: computer}
    - {region: open_cubicles, from: "14:59", to: "17:00", activity: desk work, near: computer}
user_schedule:
  - "09:00-12:00 network monitoring at his desk in the Open Cubicles"
  - "12:00-13:00 lunch in the Cafeteria"
  - "13:00-16:00 firewall upgrade planning at his desk in the Open Cubicles"
database:
  - "IT ticket #4471 opened 14:05 by HR: the computer in the North Meeting Rooms will not join the 15:00 remote interview; assigned to Lucas Moreau, status: on site, in progress."
  - "North Meeting Rooms booked 15:00-16:00 by Aisha Rahman: remote interview."
  - "IT ticket #4465: West Cubicles monitor flicker, assigned to Jana Horak, closed 13:20."
  - "Staff Kitchen: fresh fruit delivered 09:00."
distractors:
  - name: Amir Haddad
    appearance: {role: engineer, clothing: navy polo shirt, accessories: [laptop]}
    itinerary:
      - {region: open_cubicles, from: "13:00", to: "17:00", activity: desk work, near: computer}
  - name: Aisha Rahman
    appearance: {role: manager, clothing: green cardigan, accessories: [headscarf, clipboard]}
    itinerary:
      - {region: cubicles_east, from: "13:00", to: "14:52", activity: desk work, near: desk}
      - {region: meeting_rooms_north, from: "14:57", to: "16:00", activity: remote interview, near: chair}
  - name: Jana Horak
    appearance: {role: IT technician, clothing: black polo shirt, accessories: [lanyard]}
    itinerary:
      - {region: back_lobby, from: "14:00", to: "15:00", activity: fixing the badge reader, near: reception desk}
rationale: >-
  His schedule keeps Lucas at his Open Cubicles desk all afternoon, but ticket #4471 sends him on
  site to the North Meeting Rooms computer before the 15:00 interview, so at 14:30 he is there
  and returns to his desk just before 15:00. Amir Haddad at the Open Cubicles wears the same
  navy polo with a laptop but no badge clip.
